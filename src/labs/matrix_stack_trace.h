// The matrix stack as data: while a view draws, it records every modelview
// operation it issues — load, glPushMatrix, glPopMatrix, each transform call with the matrix it
// multiplies on, and the named nodes where geometry is drawn — and keeps the top of the stack in
// doubles as GL defines it (a call multiplies onto the right of the current matrix). The panel
// shows the record as a tree (each push opens a level, each pop closes it) with the modelview at
// the selected node; beside each node the view also records what GL itself held there
// (glGetFloatv), so the tree is checked against GL, not only believed. GL-free: the view feeds it
// (labs/model_drawing.h, TracedStack).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/math/mat.h"

namespace cglab {

class MatrixStackTrace {
 public:
  struct Step {
    enum class Kind { Load, Push, Pop, Transform, Node };
    Kind kind = Kind::Node;
    int depth = 0;                        // stack depth after this step (1: only the bottom matrix)
    std::string text;                     // "glRotatef(15, 1, 0, 0)", "heli0/door", "glPushMatrix()"
    Mat4d matrix = Mat4d::identity();     // Load, Transform: the matrix loaded or multiplied on
    Mat4d modelview = Mat4d::identity();  // the top of the stack after this step
    std::optional<Mat4d> gl_modelview;    // Node: what GL held there, when the view read it back
  };

  // Forgets the last frame; the stack is back to one identity matrix.
  void clear();
  void load(std::string text, const Mat4d& matrix);
  void push();
  // A pop with only the bottom matrix left is GL's stack underflow: recorded, the stack unchanged.
  void pop();
  void transform(std::string text, const Mat4d& matrix);
  void node(std::string name, std::optional<Mat4d> gl_modelview = std::nullopt);

  const std::vector<Step>& steps() const { return steps_; }
  const Mat4d& top() const { return stack_.back(); }
  int depth() const { return static_cast<int>(stack_.size()); }
  // Every push matched by a pop and no underflow: what a frame must end with.
  bool balanced() const { return stack_.size() == 1 && !underflow_; }
  // Index of the first Node step named `name`, or -1.
  int find_node(const std::string& name) const;

 private:
  void record(Step::Kind kind, std::string text, const Mat4d& matrix);
  std::vector<Mat4d> stack_{Mat4d::identity()};
  std::vector<Step> steps_;
  bool underflow_ = false;
};

}  // namespace cglab
