// HomeworkView::panel(): the homework's questions, each with its worked answer under it (the
// library's own text, homework_questions.h and homework_report.h); the questions of the step the
// figure shows open, the others closed, whenever the step changes.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "labs/homework/homework_view.h"
#include "labs/panel.h"

namespace cglab {

namespace {

// The question's lines joined into one paragraph (its continuation lines are indented for a
// terminal), so the panel can wrap it at its own width; part lists (7 a–e) keep their lines.
std::string paragraph(const std::string& text) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    const std::size_t first = line.find_first_not_of(' ');
    line = first == std::string::npos ? "" : line.substr(first);
    const bool item = line.size() > 1 && line[1] == ')' && line[0] >= 'a' && line[0] <= 'e';
    if (!out.empty()) out += item || out.back() == ':' ? "\n" : " ";
    out += item ? "   " + line : line;
    start = end + 1;
  }
  return out;
}

// Preformatted text (matrices line up) in a box that scrolls sideways when the panel is narrow.
void preformatted(const char* id, const std::string& text) {
  const std::string trimmed = text.substr(0, text.find_last_not_of('\n') + 1);
  const int lines = 1 + static_cast<int>(std::count(trimmed.begin(), trimmed.end(), '\n'));
  const float height = lines * ImGui::GetTextLineHeightWithSpacing() + ImGui::GetStyle().ScrollbarSize +
                       2 * ImGui::GetStyle().WindowPadding.y;
  ImGui::BeginChild(id, ImVec2(0, height), true, ImGuiWindowFlags_HorizontalScrollbar);
  ImGui::TextUnformatted(trimmed.c_str());
  ImGui::EndChild();
}

}  // namespace

void HomeworkView::panel() {
  ImGui::TextWrapped(
      "CMPS 415/515, Written Homework: 1 2 3 show one step, 0 all three; drag turns the figure. The "
      "answers are computed by cglab's math library (cglab homework prints them too).");
  const auto [first, last] = model_.step_questions();
  const bool step_changed = static_cast<int>(model_.step()) != shown_step_;
  shown_step_ = static_cast<int>(model_.step());
  for (int k = 1; k <= static_cast<int>(homework::kQuestionCount); ++k) {
    const std::size_t i = static_cast<std::size_t>(k - 1);
    ImGui::PushID(k);
    if (step_changed) ImGui::SetNextItemOpen(k >= first && k <= last, ImGuiCond_Always);
    const std::string title = "Question " + std::to_string(k);
    if (ImGui::CollapsingHeader(fitted_title(title).c_str())) {
      ImGui::TextWrapped("%s", paragraph(model_.questions()[i]).c_str());
      if (model_.answers())
        preformatted("answer", model_.worked_answers()[i]);
      else
        ImGui::TextDisabled("(answers hidden: w shows them)");
    }
    ImGui::PopID();
  }
}

}  // namespace cglab
