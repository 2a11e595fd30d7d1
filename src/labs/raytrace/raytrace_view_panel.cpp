// RaytraceView::panel(): the scene's lights and materials, editable (each change re-renders), what
// the renderer knows about the scene (objects, BVH, rays so far), the pixel inspector and the cast
// ray's equations.
#include <imgui.h>

#include <string>

#include "labs/raytrace/raytrace_view.h"

#include "core/counted.h"

namespace cglab {

void RaytraceView::panel() {
  if (!model_.error().empty()) {  // wrapped: the whole `cglab: FILE:LINE: message`, however narrow the panel
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.4f, 0.3f, 1));
    ImGui::TextWrapped("%s", model_.error().c_str());
    ImGui::PopStyleColor();
  }
  if (!model_.scene()) return;
  panel_student();
  panel_inspector();
  panel_user_ray();
  panel_scene_editor();
}

// The cast ray's equation per object, as `cglab raytrace ray` prints it (ray.origin, ray.direction
// and cast-ray themselves are generated controls).
void RaytraceView::panel_user_ray() const {
  if (!model_.user_ray()) return;
  if (!ImGui::CollapsingHeader("Cast ray", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const std::string text = raytrace::describe(*model_.user_ray());
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    ImGui::TextWrapped("%s", text.substr(start, end - start).c_str());
}

void RaytraceView::panel_scene_editor() {
  raytrace::Scene& scene = *model_.scene();
  const auto& bvh = model_.accelerator()->bvh();
  const raytrace::RayStats& stats = model_.total_stats();
  ImGui::Text("%s, %s; BVH %s, depth %d", counted(scene.object_count, "object").c_str(),
              counted(model_.accelerator()->primitive_count(), "primitive").c_str(),
              counted(bvh.nodes.size(), "node").c_str(), bvh.depth);
  ImGui::Text("rays so far: %llu eye, %llu reflect, %llu refract, %llu shadow",
              static_cast<unsigned long long>(stats.eye_rays), static_cast<unsigned long long>(stats.reflect_rays),
              static_cast<unsigned long long>(stats.refract_rays), static_cast<unsigned long long>(stats.shadow_rays));
  bool changed = false;
  if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
    float ambient[3] = {static_cast<float>(scene.ambient.x), static_cast<float>(scene.ambient.y),
                        static_cast<float>(scene.ambient.z)};
    if (ImGui::ColorEdit3("ambient Ia", ambient))
      scene.ambient = Vec3d(Vec3f(ambient[0], ambient[1], ambient[2])), changed = true;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      auto& l = scene.lights[i];
      ImGui::PushID(static_cast<int>(i));
      float p[3] = {static_cast<float>(l.position.x), static_cast<float>(l.position.y),
                    static_cast<float>(l.position.z)};
      float c[3] = {static_cast<float>(l.intensity.x), static_cast<float>(l.intensity.y),
                    static_cast<float>(l.intensity.z)};
      ImGui::Text("light %zu", i + 1);
      if (ImGui::DragFloat3("position", p, 0.05f)) l.position = Vec3d(Vec3f(p[0], p[1], p[2])), changed = true;
      if (ImGui::ColorEdit3("intensity", c)) l.intensity = Vec3d(Vec3f(c[0], c[1], c[2])), changed = true;
      ImGui::PopID();
    }
  }
  if (ImGui::CollapsingHeader("Materials")) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
      auto& m = scene.materials[i];
      ImGui::PushID(1000 + static_cast<int>(i));
      if (ImGui::TreeNode(m.name.c_str())) {
        auto color = [&](const char* label, Vec3d& v) {
          float c[3] = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
          if (ImGui::ColorEdit3(label, c, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR))
            v = Vec3d(Vec3f(c[0], c[1], c[2])), changed = true;
        };
        color("ka", m.ka);
        color("kd", m.kd);
        color("ks", m.ks);
        auto number = [&](const char* label, double& v, float lo, float hi) {
          float f = static_cast<float>(v);
          if (ImGui::SliderFloat(label, &f, lo, hi)) v = f, changed = true;
        };
        number("shininess", m.shininess, 0, 500);
        number("reflect", m.reflect, 0, 1);
        number("transmit", m.transmit, 0, 1);
        number("IOR", m.ior, 0.2f, 3);
        ImGui::TreePop();
      }
      ImGui::PopID();
    }
  }
  if (changed) model_.scene_edited();
}

}  // namespace cglab
