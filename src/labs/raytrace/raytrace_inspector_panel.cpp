// RaytraceView::panel_inspector(): the inspected pixel's illumination equation term by term
// (docs/reference.md, "Ray casting"): per ray, ambient ka·Ia, each light's diffuse
// and specular or why it gives nothing, the reflect and transmit weights times their rays'
// colors (total internal reflection marked), and the sum — the numbers of `raytrace explain`.
#include <imgui.h>

#include "labs/panel.h"
#include "labs/raytrace/raytrace_view.h"

namespace cglab {

using namespace raytrace;

namespace {

void text_vector(const char* label, const Vec3d& v) { ImGui::Text("%s (%.4f, %.4f, %.4f)", label, v.x, v.y, v.z); }

// The segment colors of RaytraceView::draw_ray_tree, as a legend.
void legend() {
  ImGui::TextColored(ImVec4(1, 0.3f, 1, 1), "[] pixel");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.3f, 0.9f, 1, 1), "reflect");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.4f, 1, 0.4f, 1), "refract");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(1, 0.9f, 0.2f, 1), "shadow: lit");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(1, 0.25f, 0.2f, 1), "blocked");
}

void node_terms(const RayNode& node);

void secondary_terms(const char* name, const SecondaryRay& secondary) {
  const Vec3d product = secondary.weight * secondary.ray->color;
  ImGui::TextWrapped("+ %s%s: weight (%.3f, %.3f, %.3f) x color (%.4f, %.4f, %.4f) = (%.4f, %.4f, %.4f)", name,
                     secondary.total_internal_reflection ? " (TOTAL INTERNAL REFLECTION: the mirror ray)" : "",
                     secondary.weight.x, secondary.weight.y, secondary.weight.z, secondary.ray->color.x,
                     secondary.ray->color.y, secondary.ray->color.z, product.x, product.y, product.z);
  ImGui::PushID(name);  // under total internal reflection both entries hold the same node
  node_terms(*secondary.ray);
  ImGui::PopID();
}

void node_terms(const RayNode& node) {
  const char* kind = ray_kind_name(node.kind);
  const bool open =
      node.hit ? ImGui::TreeNodeEx(&node, ImGuiTreeNodeFlags_DefaultOpen, "%s ray, depth %d: object %u at t = %.4f",
                                   kind, node.depth, static_cast<unsigned>(node.object), node.t)
               : ImGui::TreeNodeEx(&node, ImGuiTreeNodeFlags_DefaultOpen, "%s ray, depth %d: miss", kind, node.depth);
  if (!open) return;
  if (!node.hit) {
    text_vector("background", node.color);
    ImGui::TreePop();
    return;
  }
  text_vector("point", node.point);
  text_vector("normal N", node.normal);
  text_vector("  ambient", node.ambient);
  for (const LightTerm& light : node.lights) {
    if (!light.facing)
      ImGui::Text("+ light %d: faces away, N.L <= 0 (0)", light.index + 1);
    else if (!light.visible)
      ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "+ light %d: shadowed (0)", light.index + 1);
    else
      ImGui::TextWrapped("+ light %d: diffuse (%.4f, %.4f, %.4f) + specular (%.4f, %.4f, %.4f)", light.index + 1,
                         light.diffuse.x, light.diffuse.y, light.diffuse.z, light.specular.x, light.specular.y,
                         light.specular.z);
  }
  if (node.reflect) secondary_terms("reflect", *node.reflect);
  if (node.transmit) secondary_terms("transmit", *node.transmit);
  text_vector("= color", node.color);
  ImGui::TreePop();
}

// The student's ray tree: what each of the student's functions returned for the ray.
void student_terms(const StudentRay& ray, const char* name) {
  const char* kind = ray_kind_name(ray.kind);
  const bool open =
      ray.hit
          ? ImGui::TreeNodeEx(&ray, ImGuiTreeNodeFlags_DefaultOpen, "%s%s ray, depth %d: object %u at t = %.4f", name,
                              kind, ray.depth, static_cast<unsigned>(ray.object), ray.t)
          : ImGui::TreeNodeEx(&ray, ImGuiTreeNodeFlags_DefaultOpen, "%s%s ray, depth %d: miss", name, kind, ray.depth);
  if (!open) return;
  text_vector("direction", ray.ray.direction);
  if (ray.hit) {
    text_vector("point", ray.point);
    text_vector("normal N", ray.normal);
    text_vector("illuminate", ray.local);
    if (ray.total_internal) ImGui::TextUnformatted("refract: total internal reflection");
    for (const auto& s : ray.secondaries) {
      ImGui::Text("+ weight (%.3f, %.3f, %.3f) x", s.weight.x, s.weight.y, s.weight.z);
      student_terms(s.ray, "");
    }
  }
  text_vector("= color", ray.color);
  ImGui::TreePop();
}

}  // namespace

void RaytraceView::panel_student() const {
  const RaytraceStudent* student = model_.student();
  if (!student || !ImGui::CollapsingHeader("Student library", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextWrapped("%s", model_.context().student_library.c_str());
  for (const auto& note : student->notes()) ImGui::TextWrapped("- %s", note.c_str());
  if (!student->done()) ImGui::Text("tracing: %d rows of %d", student->rows_done(), model_.frame().height);
  const auto& d = student->divergence();
  if (!d) {
    if (student->done()) ImGui::TextWrapped("Every pixel agrees with the rule (hit exact, t and colour to 1e-6).");
    return;
  }
  ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "%zu pixels differ; the first (ringed):", student->differing_pixels());
  ImGui::TextWrapped("%s", d->message.c_str());
  ImGui::TextColored(ImVec4(1, 0.55f, 0.1f, 1), "your rays (dashed):");
  ImGui::PushID("student");
  student_terms(d->student, "");
  ImGui::PopID();
  ImGui::TextUnformatted("cglab's rays, as `cglab raytrace explain` (solid):");
  legend();
  ImGui::PushID("reference");
  node_terms(d->reference.samples.front());
  ImGui::PopID();
}

void RaytraceView::panel_inspector() const {
  if (!model_.inspector_on()) return;
  if (!ImGui::CollapsingHeader(fitted_title("Pixel inspector").c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  const auto& explanation = model_.inspected();
  if (!explanation) {
    ImGui::TextWrapped("Click a pixel of the image (or action inspect:I,J).");
    return;
  }
  ImGui::TextWrapped(
      "pixel (%d, %d): value (%d, %d, %d) = round(255 clamp(color)), as `cglab raytrace explain --pixel %d,%d`",
      explanation->i, explanation->j, explanation->value[0], explanation->value[1], explanation->value[2],
      explanation->i, explanation->j);
  ImGui::TextWrapped(
      "color = ambient ka*Ia + sum of visible lights [diffuse Il*kd*(N.L) + specular Il*ks*(R.V)^n] + "
      "kr*color(reflect) + kt*color(transmit)");
  legend();
  const raytrace::Frame& frame = model_.frame();
  if (frame.samples[frame.index(explanation->i, explanation->j)] > 1)
    ImGui::TextWrapped(
        "(the pixel-center ray of the first pass; the refinement passes have since averaged in %u jittered samples)",
        frame.samples[frame.index(explanation->i, explanation->j)] - 1);
  node_terms(explanation->samples.front());
}

}  // namespace cglab
