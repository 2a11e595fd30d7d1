// The ray-casting lab with a student's library (docs/exercises.md "Ray casting"): the image traced
// again, one ray per pixel centre, with the student's intersections, illuminate (the shadow test
// included), reflect and refract in the child process (exercise/student_library.h) — each
// function the student has not written is cglab's rule (exercise/raytrace_exercise.h), and the
// notes say whose is whose. Rows are traced from the top one down, a row's rays level by level
// (eye rays, then their secondaries up to depth 5): one batched call per function and level, all
// of a row within one time budget. Each pixel is checked against `raytrace explain`'s tree of the
// same ray (raytrace/ray_explanation.h) with the grader's tolerance (the hit exact, t and colours
// 1e-6 relative); the first pixel in scan order that departs is the divergence, with both ray
// trees. A crash, a hang or a NaN leaves the lab on cglab's rules for the rest of the session.
// GL-free.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "exercise/raytrace_exercise.h"
#include "exercise/student_library.h"
#include "labs/raytrace/model/pixel_inspector.h"
#include "raytrace/accelerator.h"
#include "raytrace/ray_explanation.h"
#include "raytrace/scene.h"

namespace cglab {

// One ray as the student's functions traced it: what the intersections, illuminate, reflect and
// refract returned for it (or cglab's rule, for a function the student has not written).
struct StudentSecondary;

struct StudentRay {
  raytrace::RayKind kind = raytrace::RayKind::eye;
  int depth = 1;
  raytrace::Ray ray{};
  bool hit = false;
  std::uint32_t object = 0;  // the --ids id
  double t = 0;
  Vec3d point{}, normal{};  // the normal unit and facing the ray
  Vec3d local{};            // illuminate's colour: ka·Ia and the unshadowed lights
  bool total_internal = false;
  std::vector<StudentSecondary> secondaries;  // the mirror ray first, then the refracted one
  Vec3d color{};
};

struct StudentSecondary {
  Vec3d weight;
  StudentRay ray;
};

// The segments of the student's ray tree, as ray_tree_segments draws cglab's (no shadow rays:
// illuminate does its shadow test inside).
std::vector<RaySegment> student_ray_segments(const StudentRay& root, double miss_length);

struct StudentTraceNode;  // one ray of a row being traced (raytrace_student.cpp)

class RaytraceStudent {
 public:
  RaytraceStudent(const std::string& library, const std::string& runner);

  struct Divergence {
    int i = 0, j = 0;     // the pixel (j from the bottom)
    std::string message;  // which ray and function departs, with both values
    raytrace::PixelExplanation reference;
    StudentRay student;
  };

  // The scene or its camera changed: trace again from the top row.
  void restart(const raytrace::Scene& scene);
  // Traces rows until `seconds` have passed on `clock` (0: every row left).
  void advance(const raytrace::Scene& scene, const raytrace::Accelerator& accel, double seconds,
               const std::function<double()>& clock);
  bool done() const { return next_row_ >= height_; }
  int rows_done() const { return next_row_; }

  // RGB8, rows bottom-up like the lab's image: the student's colours; the difference (dim where
  // the two agree, red where the eye ray's hit differs, yellow where the colour does, brighter
  // the larger the difference). Rows not traced yet are a grey checkerboard.
  std::vector<std::uint8_t> student_image() const;
  std::vector<std::uint8_t> difference_image() const;

  // Per function, whose the image uses and why ("illuminate: yours", "refract: cglab's (…)").
  std::vector<std::string> notes() const;
  const std::optional<Divergence>& divergence() const { return divergence_; }
  std::size_t differing_pixels() const { return differing_; }

 private:
  using Node = StudentTraceNode;
  bool use_student(int function);
  void trace_row(const raytrace::Scene& scene, const raytrace::Accelerator& accel, int j);
  // The student's results of `function` for `count` calls (`size` values each), or nullopt: use
  // the rule (whose_ says why).
  std::optional<std::vector<double>> call(int function, int count, const std::vector<double>& arguments,
                                          std::size_t size);
  void intersect(const raytrace::Scene& scene, std::vector<Node>& nodes, std::size_t begin, std::size_t end);
  void shade(const raytrace::Scene& scene, std::vector<Node>& nodes, std::size_t begin, std::size_t end);
  void directions(const raytrace::Scene& scene, std::vector<Node>& nodes, std::size_t begin, std::size_t end);
  std::optional<std::string> departure(const raytrace::RayNode& reference, const std::vector<Node>& nodes,
                                       std::size_t k, const std::string& which) const;
  StudentRay tree(const std::vector<Node>& nodes, std::size_t k) const;

  std::unique_ptr<exercise::StudentLibrary> library_;
  std::vector<std::string> refused_;  // per function: empty, or why cglab's rule is used ("cglab's (…)")
  std::string unsupported_;           // why this scene is left to cglab's rules
  std::string broken_;                // non-empty once the student's code crashed, hung or gave NaN
  long long deadline_ms_ = 0;         // of the row being traced
  int width_ = 0, height_ = 0, next_row_ = 0;
  std::vector<Vec3d> student_, reference_;
  std::vector<std::uint8_t> state_;  // per pixel: 0 not traced, 1 agrees, 2 the hit differs, 3 the colour
  std::size_t differing_ = 0;
  std::optional<Divergence> divergence_;
  exercise::ShadingScene occluders_;   // the scene's lights and objects, for illuminate
  std::vector<double> shading_scene_;  // the same, packed as illuminate's arguments
};

}  // namespace cglab
