// See matrix_stack_trace.h.
#include "labs/matrix_stack_trace.h"

namespace cglab {

void MatrixStackTrace::clear() {
  stack_.assign(1, Mat4d::identity());
  steps_.clear();
  underflow_ = false;
}

void MatrixStackTrace::record(Step::Kind kind, std::string text, const Mat4d& matrix) {
  Step step;
  step.kind = kind;
  step.depth = depth();
  step.text = std::move(text);
  step.matrix = matrix;
  step.modelview = top();
  steps_.push_back(std::move(step));
}

void MatrixStackTrace::load(std::string text, const Mat4d& matrix) {
  stack_.back() = matrix;
  record(Step::Kind::Load, std::move(text), matrix);
}

void MatrixStackTrace::push() {
  stack_.push_back(stack_.back());
  record(Step::Kind::Push, "glPushMatrix()", Mat4d::identity());
}

void MatrixStackTrace::pop() {
  if (stack_.size() > 1)
    stack_.pop_back();
  else
    underflow_ = true;
  record(Step::Kind::Pop, "glPopMatrix()", Mat4d::identity());
}

void MatrixStackTrace::transform(std::string text, const Mat4d& matrix) {
  stack_.back() = stack_.back() * matrix;
  record(Step::Kind::Transform, std::move(text), matrix);
}

void MatrixStackTrace::node(std::string name, std::optional<Mat4d> gl_modelview) {
  record(Step::Kind::Node, std::move(name), Mat4d::identity());
  steps_.back().gl_modelview = gl_modelview;
}

int MatrixStackTrace::find_node(const std::string& name) const {
  for (std::size_t i = 0; i < steps_.size(); ++i)
    if (steps_[i].kind == Step::Kind::Node && steps_[i].text == name) return static_cast<int>(i);
  return -1;
}

}  // namespace cglab
