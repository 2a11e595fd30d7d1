// RasterView::panel(): the numbers behind the overlay — the last triangle's vertices in y order,
// which side L02 is on, and every visible scan line's xL, xR and span, so a student can check the
// ⌈xL⌉ … ⌊xR⌋ rule line by line; in step mode, the current step's running values.
#include <imgui.h>

#include <cstdio>

#include "labs/raster/raster_view.h"

#include "core/counted.h"
#include "labs/panel.h"

namespace cglab {

void RasterView::step_panel() const {
  ImGui::Separator();
  const auto& steps = model_.steps();
  if (!steps) {
    ImGui::TextDisabled("Step mode: draw a triangle first.");
    return;
  }
  ImGui::Text("Step %zu of %zu", model_.steps_done(), steps->steps().size());
  ImGui::TextDisabled("Right/Left: a step, Up/Down: a line, Home/End");
  if (!model_.overlay()) ImGui::TextDisabled("o: show the step on the pixel grid");
  // Which edge is tracked where: L02 on every line, L01 below y1, L12 from y1 on.
  if (const auto& trace = model_.canvas().last_trace(); trace && !model_.canvas().triangles().empty()) {
    const raster::Triangle& t = model_.canvas().triangles().back();
    const int y0 = t[std::size_t(trace->order[0])].y, y1 = t[std::size_t(trace->order[1])].y,
              y2 = t[std::size_t(trace->order[2])].y;
    ImGui::Text("L02 on y = %d..%d; L01 on %d..%d, L12 on %d..%d", y0, y2, y0, y1 - 1, y1, y2);
  }
  const raster::ScanSteps::Step* current = model_.current_step();
  if (!current) {
    ImGui::TextDisabled("Nothing drawn yet: the next step is the first scan line.");
    return;
  }
  const raster::ScanLineValues& line = steps->lines()[current->line];
  const char* left = raster::edge_name(line.edge_left);
  const char* right = raster::edge_name(line.edge_right);
  ImGui::Text("Scan line y = %d: left %s, right %s", line.y, left, right);
  if (current->line > 0) {
    const raster::ScanLineValues& below = steps->lines()[current->line - 1];
    if (below.edge_left != line.edge_left || below.edge_right != line.edge_right)
      ImGui::TextColored(ImVec4(1.f, 0.9f, 0.2f, 1.f), "y = y1: L01 ends here, L12 begins.");
  }
  ImGui::Text("xL = %.6f   xR = %.6f", line.x_left, line.x_right);
  ImGui::Text("ceil(xL) = %d   floor(xR) = %d%s", line.first, line.last, line.first > line.last ? "   (no pixel)" : "");
  ImGui::Text("R_L G_L B_L = %.3f %.3f %.3f", line.color_left.x, line.color_left.y, line.color_left.z);
  ImGui::Text("R_R G_R B_R = %.3f %.3f %.3f", line.color_right.x, line.color_right.y, line.color_right.z);
  ImGui::Text("delta R G B = %.3f %.3f %.3f", line.delta.x, line.delta.y, line.delta.z);
  ImGui::Text("R = R_L + (ceil(xL) - xL) * delta");
  ImGui::Text("  = %.4f %.4f %.4f", line.start.x, line.start.y, line.start.z);
  if (current->x != raster::ScanSteps::kLineStart) {
    const Vec3d c = raster::ScanSteps::color_at(line, current->x);
    const raster::Rgb8 p = steps->after().pixel(current->x, line.y);
    ImGui::Text("pixel (%d, %d): R G B = %.3f %.3f %.3f", current->x, line.y, c.x, c.y, c.z);
    ImGui::Text("  stored %d %d %d", p[0], p[1], p[2]);
  }
}

// With --student: whose scan conversion the student view draws, and the first divergence with
// the rule's values on its scan line and both pixels.
void RasterView::student_panel() const {
  ImGui::Separator();
  ImGui::TextWrapped("Student library: %s", model_.context().student_library.c_str());
  for (const auto& note : model_.student_notes()) ImGui::TextWrapped("- %s", note.c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped(
      "view: reference / student / difference (red: only the rule covers, green: only yours, "
      "yellow: colours differ)");
  ImGui::PopStyleColor();
  const auto& divergence = model_.divergence();
  if (!divergence) {
    if (model_.student_compared() > 0)
      ImGui::TextColored(ImVec4(0.5f, 1.f, 0.5f, 1.f), "Your code agrees with the rule on %s it drew.",
                         model_.student_compared() == 1
                             ? "the 1 triangle"
                             : ("all " + counted(model_.student_compared(), "triangle")).c_str());
    else
      ImGui::TextDisabled("No triangle drawn by your code yet.");
    return;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.9f, 0.2f, 1.f));
  ImGui::TextWrapped("First divergence: triangle %zu, pixel (%d, %d) (the ring)", divergence->triangle + 1,
                     divergence->at.x, divergence->at.y);
  ImGui::PopStyleColor();
  ImGui::TextWrapped("%s", divergence->at.message.c_str());
  const raster::Triangle& t = model_.canvas().triangles()[divergence->triangle];
  const int w = model_.canvas().frame().width(), h = model_.canvas().frame().height();
  for (const raster::ScanLineValues& line : raster::trace_scan_lines(w, h, t[0], t[1], t[2])) {
    if (line.y != divergence->at.y) continue;
    ImGui::Text("rule on y = %d: xL = %.4f, xR = %.4f", line.y, line.x_left, line.x_right);
    ImGui::Text("  ceil(xL) = %d, floor(xR) = %d", line.first, line.last);
    ImGui::TextWrapped("  start R G B = %.2f %.2f %.2f, delta = %.2f %.2f %.2f", line.start.x, line.start.y,
                       line.start.z, line.delta.x, line.delta.y, line.delta.z);
  }
}

void RasterView::panel() {
  ImGui::TextWrapped(
      "Click three times in the frame buffer: each click is a vertex (colors above, in click order). "
      "Right click: undo.");
  if (model_.has_student()) student_panel();
  if (model_.step_mode()) step_panel();
  const raster::Canvas& canvas = model_.canvas();
  const auto& trace = canvas.last_trace();
  if (!trace || canvas.triangles().empty()) {
    ImGui::TextDisabled("No triangle yet.");
    return;
  }
  const raster::Triangle& t = canvas.triangles().back();
  ImGui::Separator();
  ImGui::Text("Last triangle, sorted by y:");
  for (int k = 0; k < 3; ++k) {
    const raster::Vertex& v = t[std::size_t(trace->order[k])];
    char line[128];
    std::snprintf(line, sizeof line, "v%d = (%d, %d)  color %.0f %.0f %.0f  (click %d)", k, v.x, v.y, v.color.x,
                  v.color.y, v.color.z, trace->order[k] + 1);
    wrapped_bullet(line);
  }
  ImGui::Text("L02 is the %s edge (v1 lies %s of it).", trace->long_edge_left ? "left" : "right",
              trace->long_edge_left ? "right" : "left or on it");
  ImGui::Text("%zu visible scan lines.", trace->lines.size());
  if (ImGui::BeginTable("scanlines", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY,
                        ImVec2(0, 260))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const char* name : {"y", "edges", "xL", "xR", "pixels"}) ImGui::TableSetupColumn(name);
    ImGui::TableHeadersRow();
    ImGuiListClipper clipper;
    clipper.Begin(int(trace->lines.size()));
    while (clipper.Step())
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const raster::TracedScanLine& line = trace->lines[std::size_t(i)];
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::Text("%d", line.y);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(line.half == 0 ? "L01, L02" : "L12, L02");
        ImGui::TableNextColumn();
        ImGui::Text("%.4f", line.x_left);
        ImGui::TableNextColumn();
        ImGui::Text("%.4f", line.x_right);
        ImGui::TableNextColumn();
        if (line.first <= line.last)
          ImGui::Text("%d .. %d", line.first, line.last);
        else
          ImGui::TextDisabled("none");
      }
    ImGui::EndTable();
  }
}

}  // namespace cglab
