// The particles lab's own panel widgets (below the generated controls): live plots of particle
// count, mean speed and kinetic energy; the legend's meaning; the Bézier animation's state with the
// forward-vs-direct difference; a curve editor that drags the input values and saves the file; and
// the teaching views' numbers (particles_view_explain.cpp).
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/counted.h"
#include "core/error.h"
#include "labs/panel.h"
#include "labs/particles/particles_view.h"

namespace cglab {

namespace {

void plot(const char* label, const std::array<float, 240>& values, int next, int size, const char* format) {
  // Unroll the ring buffer oldest-first.
  std::array<float, 240> ordered{};
  for (int i = 0; i < size; ++i)
    ordered[static_cast<std::size_t>(i)] = values[static_cast<std::size_t>((next - size + i + 240) % 240)];
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, format, size ? ordered[static_cast<std::size_t>(size - 1)] : 0.f);
  ImGui::PlotLines(fitted_label(label).c_str(), ordered.data(), size, 0, overlay, FLT_MAX, FLT_MAX, ImVec2(0, 50));
}

}  // namespace

void ParticlesView::panel() {
  const auto& h = model_.history();
  static_assert(ParticlesModel::kHistory == 240, "plot() unrolls a 240-sample ring buffer");
  ImGui::Separator();
  ImGui::TextUnformatted("Live plots");
  plot("particles", h.count, h.next, h.size, "%.0f");
  plot("mean speed", h.speed, h.next, h.size, "%.3f");
  plot("kinetic energy", h.energy, h.next, h.size, "%.4g");
  ImGui::Text("update: %.2f ms per frame, %s", model_.step_ms(), counted(model_.system().threads(), "thread").c_str());

  ImGui::Separator();
  ImGui::TextUnformatted("Legend");
  if (model_.appearance().color_by == static_cast<int>(ColorBy::Speed))
    ImGui::TextWrapped("Color = speed |v|: blue 0 ... red %.3g (speed_scale) and above.",
                       model_.appearance().speed_scale);
  else
    ImGui::TextWrapped(
        "Color = age, %% of the longest life used: white-yellow newborn ... dim red at 100%% (fading out).");
  panel_curve();
  panel_teaching();
  if (model_.has_student()) panel_student();
}

void ParticlesView::panel_curve() {
  const curves::BezierCurve* curve = model_.curve();
  const curves::CurveWalker* walker = model_.walker();
  ImGui::Separator();
  ImGui::TextUnformatted("Bezier animation");
  if (curve == nullptr) {
    ImGui::TextWrapped("no curve loaded: %s", model_.curve_message().c_str());
    return;
  }
  ImGui::TextWrapped("%s", model_.curve_path().c_str());
  ImGui::Text("segment %zu of %zu, t = %.4f (%s a segment)", walker->segment() + 1, curve->segment_count(), walker->t(),
              counted(walker->steps_per_segment(), "step").c_str());
  ImGui::Text("%s; |forward - direct| = %.3g", model_.forward_method() ? "forward differences" : "direct T*M_B*G_B",
              model_.forward_error());
  ImGui::TextWrapped("columns: emitter x y z%s%s", curve->dimension() >= 6 ? " | attractor x y z" : "",
                     curve->dimension() >= 7 ? " | k1 factor" : "");
  if (curve->dimension() >= 7 && model_.animate_curve())
    ImGui::TextWrapped(
        "k1 = your k1 %.3g x curve %.3g / mean %.3g = %.3g (the curve scales your k1; its loop average is yours)",
        model_.user_k1(), walker->value()[6], model_.k1_reference(), model_.system().parameters().k1);
  if (!model_.curve_message().empty()) ImGui::TextWrapped("%s", model_.curve_message().c_str());

  if (ImGui::TreeNode("Curve editor")) {
    auto points = curve->points();
    bool changed = false;
    for (std::size_t i = 0; i < points.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      const int dim = static_cast<int>(points[i].size());
      changed |= ImGui::DragScalarN("##set", ImGuiDataType_Double, points[i].data(), std::min(dim, 7), 0.02f, nullptr,
                                    nullptr, "%.2f");
      ImGui::SameLine();
      ImGui::Text("p%zu", i);
      ImGui::PopID();
    }
    if (ImGui::Button("add set")) points.push_back(points.back()), changed = true;
    ImGui::SameLine();
    if (ImGui::Button("remove last") && points.size() > 3) points.pop_back(), changed = true;
    if (changed) model_.set_curve_points(std::move(points));
    if (ImGui::Button("save")) {
      try {
        model_.controls().invoke("curve.save:" + model_.curve_path());  // through the action: a shipped file is refused
        model_.set_curve_message("saved " + model_.curve_path());
      } catch (const Error& e) {
        model_.set_curve_message(e.what());
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("reload")) model_.load_curve(model_.curve_path());
    ImGui::TreePop();
  }
}

}  // namespace cglab
