// RasterLab::panel(): the numbers behind the overlay — the last triangle's vertices in y order,
// which side L02 is on, and every visible scan line's xL, xR and span, so a student can check the
// ⌈xL⌉ … ⌊xR⌋ rule line by line.
#include <imgui.h>

#include "labs/raster/raster_lab.h"

namespace cglab {

void RasterLab::panel() {
  ImGui::TextWrapped("Click three times in the frame buffer: each click is a vertex (colors above, in click order). "
                     "Right click: undo.");
  const auto& trace = canvas_.last_trace();
  if (!trace || canvas_.triangles().empty()) {
    ImGui::TextDisabled("No triangle yet.");
    return;
  }
  const raster::Triangle& t = canvas_.triangles().back();
  ImGui::Separator();
  ImGui::Text("Last triangle, sorted by y:");
  for (int k = 0; k < 3; ++k) {
    const raster::Vertex& v = t[std::size_t(trace->order[k])];
    ImGui::BulletText("v%d = (%d, %d)  color %.0f %.0f %.0f  (click %d)", k, v.x, v.y, v.color.x, v.color.y, v.color.z,
                      trace->order[k] + 1);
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
