// The particles lab's own panel widgets (below the generated controls): live plots of particle
// count, mean speed and kinetic energy; the legend's meaning; the Bézier animation's state with the
// forward-vs-direct difference; and a curve editor that drags the input values and saves the file.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "labs/particles/particles_lab.h"

namespace cglab {

namespace {

void plot(const char* label, const std::array<float, 240>& values, int next, int size, const char* format) {
  // Unroll the ring buffer oldest-first.
  std::array<float, 240> ordered{};
  for (int i = 0; i < size; ++i) ordered[static_cast<std::size_t>(i)] = values[static_cast<std::size_t>((next - size + i + 240) % 240)];
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, format, size ? ordered[static_cast<std::size_t>(size - 1)] : 0.f);
  ImGui::PlotLines(label, ordered.data(), size, 0, overlay, FLT_MAX, FLT_MAX, ImVec2(0, 50));
}

}  // namespace

void ParticlesLab::panel() {
  static_assert(kHistory == 240, "plot() unrolls a 240-sample ring buffer");
  ImGui::Separator();
  ImGui::TextUnformatted("Live plots");
  plot("particles", count_history_, history_next_, history_size_, "%.0f");
  plot("mean speed", speed_history_, history_next_, history_size_, "%.3f");
  plot("kinetic energy", energy_history_, history_next_, history_size_, "%.4g");
  ImGui::Text("update: %.2f ms per frame, %d threads", step_ms_, system_->threads());

  ImGui::Separator();
  ImGui::TextUnformatted("Legend");
  if (color_mode_ == kBySpeed) ImGui::TextWrapped("Color = speed |v|: blue 0 ... red %.3g (speed_scale) and above.", speed_scale_);
  else ImGui::TextWrapped("Color = age, %% of the longest life used: white-yellow newborn ... dim red at 100%% (fading out).");

  ImGui::Separator();
  ImGui::TextUnformatted("Bezier animation");
  if (!curve_) {
    ImGui::TextWrapped("no curve loaded: %s", curve_message_.c_str());
    return;
  }
  ImGui::TextWrapped("%s", curve_path_.c_str());
  ImGui::Text("segment %zu of %zu, t = %.4f (%d steps a segment)", walker_->segment() + 1, curve_->segment_count(), walker_->t(),
              walker_->steps_per_segment());
  ImGui::Text("%s; |forward - direct| = %.3g", curve_method_ ? "forward differences" : "direct T*M_B*G_B", forward_error_);
  ImGui::TextWrapped("columns: emitter x y z%s%s", curve_->dimension() >= 6 ? " | attractor x y z" : "",
                     curve_->dimension() >= 7 ? " | k1 factor" : "");
  if (curve_->dimension() >= 7 && animate_curve_)
    ImGui::TextWrapped("k1 = your k1 %.3g x curve %.3g / mean %.3g = %.3g (the curve scales your k1; its loop average is yours)", k1_,
                       walker_->value()[6], k1_reference_, system_->parameters().k1);
  if (!curve_message_.empty()) ImGui::TextWrapped("%s", curve_message_.c_str());

  if (ImGui::TreeNode("Curve editor")) {
    auto points = curve_->points();
    bool changed = false;
    for (std::size_t i = 0; i < points.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      const int dim = static_cast<int>(points[i].size());
      changed |= ImGui::DragScalarN("##set", ImGuiDataType_Double, points[i].data(), std::min(dim, 7), 0.02f, nullptr, nullptr, "%.2f");
      ImGui::SameLine();
      ImGui::Text("p%zu", i);
      ImGui::PopID();
    }
    if (ImGui::Button("add set")) points.push_back(points.back()), changed = true;
    ImGui::SameLine();
    if (ImGui::Button("remove last") && points.size() > 3) points.pop_back(), changed = true;
    if (changed) {
      curve_ = std::make_unique<curves::BezierCurve>(points);
      rebuild_curve();
    }
    if (ImGui::Button("save")) {
      try {
        controls_.invoke("curve.save:" + curve_path_);  // through the action: a shipped file is refused
        curve_message_ = "saved " + curve_path_;
      } catch (const Error& e) {
        curve_message_ = e.what();
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("reload")) load_curve(curve_path_);
    ImGui::TreePop();
  }
}

}  // namespace cglab
