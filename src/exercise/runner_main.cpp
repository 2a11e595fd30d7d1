// cglab-exercise-runner LAB LIBRARY MEMORY_MIB: the child process that runs a student's library
// (docs/exercises.md). cglab starts it (student_library.h), so whatever the student's code does —
// crash, loop, exhaust memory, throw — happens here and not in cglab. It loads the library, asks
// it for LAB's table (include/cglab/exercise.h), answers with which functions the table holds,
// then answers requests one at a time: unpack the arguments (the order of exercise_calls.cpp),
// call the student's function, pack its results. Requests come on standard input, answers go to
// what was standard output; the student's own printing goes to standard error.
#include <dlfcn.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "cglab/exercise.h"
#include "exercise/exercise_catalog.h"
#include "exercise/wire.h"

namespace cglab::exercise {
namespace {

cglab_vec3 get_vec3(WireReader& in) {
  cglab_vec3 v;
  v.x = in.get();
  v.y = in.get();
  v.z = in.get();
  return v;
}
void put_vec3(WireWriter& out, const cglab_vec3& v) { out.put(v.x).put(v.y).put(v.z); }
cglab_mat4 get_mat4(WireReader& in) {
  cglab_mat4 m;
  for (auto& row : m.m) in.get(row, 4);
  return m;
}
void put_mat4(WireWriter& out, const cglab_mat4& m) {
  for (const auto& row : m.m) out.put(row, 4);
}

// The frame buffer of one raster call: every set_pixel inside it, in call order.
struct RecordedFrame {
  cglab_frame_buffer frame;
  std::vector<double> pixels;  // x, y, r, g, b per call
  std::size_t max_calls = 0;
  bool overflow = false;
};

void record_pixel(cglab_frame_buffer* frame, int x, int y, double r, double g, double b) {
  auto* recorded = static_cast<RecordedFrame*>(frame->host);
  if (x < 0 || y < 0 || x >= frame->width || y >= frame->height) return;
  if (recorded->pixels.size() / 5 >= recorded->max_calls) {
    recorded->overflow = true;
    return;
  }
  const double values[5] = {double(x), double(y), r, g, b};
  recorded->pixels.insert(recorded->pixels.end(), values, values + 5);
}

class Runner {
 public:
  Runner(Lab lab, const void* table) : lab_(lab), table_(table) {}

  std::vector<double> available() const {
    std::vector<double> flags;
    for (std::size_t i = 0; i < exercise_functions(lab_).size(); ++i) flags.push_back(pointer(int(i)) ? 1 : 0);
    return flags;
  }

  // Calls function `index` with the request's values (`count` times, one call's arguments after
  // the other, when `batch`: wire.h's kBatchRequest); the reply's kind, text and results.
  Frame call(int index, const std::vector<double>& values, bool batch = false) {
    Frame reply;
    if (index < 0 || index >= int(exercise_functions(lab_).size()) || !pointer(index)) {
      reply.kind = static_cast<std::uint32_t>(Reply::missing);
      return reply;
    }
    WireReader in(values);
    WireWriter out;
    const char* status = nullptr;
    try {
      const int count = batch ? in.get_int() : 1;
      for (int i = 0; i < count && !status; ++i) {
        const std::size_t before = out.values().size();
        status = dispatch(index, in, out);
        if (status) out.values().resize(before);  // a refused call's results are not the batch's
      }
    } catch (const std::exception& e) {
      reply.kind = static_cast<std::uint32_t>(Reply::threw);
      reply.text = e.what();
      return reply;
    } catch (...) {
      reply.kind = static_cast<std::uint32_t>(Reply::threw);
      reply.text = "an exception that is no std::exception";
      return reply;
    }
    if (status) {
      reply.kind = static_cast<std::uint32_t>(Reply::refused);
      reply.text = std::string(status, strnlen(status, 200));
      reply.values = std::move(out.values());
      return reply;
    }
    reply.values = std::move(out.values());
    return reply;
  }

 private:
  template <typename Table> const Table& table() const { return *static_cast<const Table*>(table_); }

  // The function pointer at `index` of the lab's table, as an untyped pointer (null: missing).
  const void* pointer(int index) const {
    switch (lab_) {
      case Lab::raster:
        return reinterpret_cast<const void*>(table<cglab_raster_table>().scan_convert_triangle);
      case Lab::rotations: {
        const auto& t = table<cglab_rotations_table>();
        const void* p[] = {
            reinterpret_cast<const void*>(t.euler_apply),         reinterpret_cast<const void*>(t.euler_matrix),
            reinterpret_cast<const void*>(t.local_matrix_apply),  reinterpret_cast<const void*>(t.world_matrix_apply),
            reinterpret_cast<const void*>(t.matrix_to_gl),        reinterpret_cast<const void*>(t.quaternion_apply),
            reinterpret_cast<const void*>(t.quaternion_to_rotate)};
        return p[index];
      }
      case Lab::flight: {
        const auto& t = table<cglab_flight_table>();
        const void* p[] = {reinterpret_cast<const void*>(t.follow_camera),
                           reinterpret_cast<const void*>(t.shadow_matrix)};
        return p[index];
      }
      case Lab::raytrace: {
        const auto& t = table<cglab_raytrace_table>();
        const void* p[] = {reinterpret_cast<const void*>(t.intersect_sphere),
                           reinterpret_cast<const void*>(t.intersect_plane),
                           reinterpret_cast<const void*>(t.intersect_triangle),
                           reinterpret_cast<const void*>(t.illuminate),
                           reinterpret_cast<const void*>(t.reflect),
                           reinterpret_cast<const void*>(t.refract)};
        return p[index];
      }
      case Lab::particles: {
        const auto& t = table<cglab_particles_table>();
        const void* p[] = {reinterpret_cast<const void*>(t.euler_step), reinterpret_cast<const void*>(t.bounce),
                           reinterpret_cast<const void*>(t.bezier_samples)};
        return p[index];
      }
    }
    return nullptr;
  }

  const char* dispatch(int index, WireReader& in, WireWriter& out) {
    switch (lab_) {
      case Lab::raster:
        return raster(in, out);
      case Lab::rotations:
        return rotations(index, in, out);
      case Lab::flight:
        return flight(index, in, out);
      case Lab::raytrace:
        return raytrace(index, in, out);
      case Lab::particles:
        return particles(index, in, out);
    }
    return "unknown lab";
  }

  const char* raster(WireReader& in, WireWriter& out) {
    RecordedFrame recorded;
    recorded.frame.width = in.get_int();
    recorded.frame.height = in.get_int();
    recorded.frame.set_pixel = record_pixel;
    recorded.frame.host = &recorded;
    recorded.max_calls = 4 * std::size_t(recorded.frame.width) * std::size_t(recorded.frame.height) + 1024;
    cglab_vertex vertices[3];
    for (auto& v : vertices) {
      v.x = in.get_int();
      v.y = in.get_int();
      v.r = in.get();
      v.g = in.get();
      v.b = in.get();
    }
    const char* status = table<cglab_raster_table>().scan_convert_triangle(&recorded.frame, vertices);
    out.put(recorded.overflow ? 1 : 0);
    out.put(recorded.pixels.data(), recorded.pixels.size());
    return status;
  }

  const char* rotations(int index, WireReader& in, WireWriter& out) {
    const auto& t = table<cglab_rotations_table>();
    const char* status = nullptr;
    if (index == 0) {  // euler_apply
      double angles[3];
      in.get(angles, 3);
      const int axis = in.get_int(), sign = in.get_int();
      status = t.euler_apply(angles, axis, sign);
      out.put(angles, 3);
    } else if (index == 1) {  // euler_matrix
      double angles[3];
      in.get(angles, 3);
      cglab_mat4 m{};
      status = t.euler_matrix(angles, &m);
      put_mat4(out, m);
    } else if (index == 2 || index == 3) {  // local/world_matrix_apply
      cglab_mat4 m = get_mat4(in);
      const int axis = in.get_int(), sign = in.get_int();
      status = (index == 2 ? t.local_matrix_apply : t.world_matrix_apply)(&m, axis, sign);
      put_mat4(out, m);
    } else if (index == 4) {  // matrix_to_gl
      const cglab_mat4 m = get_mat4(in);
      float gl[16] = {};
      status = t.matrix_to_gl(&m, gl);
      for (float v : gl) out.put(v);
    } else if (index == 5) {  // quaternion_apply
      double q[4];
      in.get(q, 4);
      const int axis = in.get_int(), sign = in.get_int();
      status = t.quaternion_apply(q, axis, sign);
      out.put(q, 4);
    } else {  // quaternion_to_rotate
      double q[4];
      in.get(q, 4);
      double angle = 0, axis[3] = {0, 0, 0};
      status = t.quaternion_to_rotate(q, &angle, axis);
      out.put(angle).put(axis, 3);
    }
    return status;
  }

  const char* flight(int index, WireReader& in, WireWriter& out) {
    const auto& t = table<cglab_flight_table>();
    if (index == 0) {
      cglab_camera camera;
      camera.azimuth_deg = in.get();
      camera.elevation_deg = in.get();
      camera.distance = in.get();
      camera.chase = in.get_int();
      const cglab_mat4 pose = get_mat4(in);
      cglab_mat4 C{}, T{};
      const char* status = t.follow_camera(&camera, &pose, &C, &T);
      put_mat4(out, C);
      put_mat4(out, T);
      return status;
    }
    const cglab_vec3 light = get_vec3(in);
    const double ground_y = in.get();
    cglab_mat4 shadow{};
    const char* status = t.shadow_matrix(&light, ground_y, &shadow);
    put_mat4(out, shadow);
    return status;
  }

  static cglab_ray get_ray(WireReader& in) {
    cglab_ray ray;
    ray.origin = get_vec3(in);
    ray.direction = get_vec3(in);
    return ray;
  }
  static cglab_sphere get_sphere(WireReader& in) {
    cglab_sphere s;
    s.center = get_vec3(in);
    s.radius = in.get();
    return s;
  }
  static cglab_plane get_plane(WireReader& in) {
    cglab_plane p;
    p.normal = get_vec3(in);
    p.offset = in.get();
    return p;
  }
  static cglab_triangle get_triangle(WireReader& in) {
    cglab_triangle t;
    t.v0 = get_vec3(in);
    t.v1 = get_vec3(in);
    t.v2 = get_vec3(in);
    return t;
  }
  template <typename T> static std::vector<T> get_list(WireReader& in, T (*get_one)(WireReader&)) {
    const int count = in.get_int();
    if (count < 0 || std::size_t(count) > in.remaining()) throw std::runtime_error("bad list length");
    std::vector<T> list;
    for (int i = 0; i < count; ++i) list.push_back(get_one(in));
    return list;
  }
  static cglab_light get_light(WireReader& in) {
    cglab_light l;
    l.position = get_vec3(in);
    l.intensity = get_vec3(in);
    return l;
  }

  const char* raytrace(int index, WireReader& in, WireWriter& out) {
    const auto& t = table<cglab_raytrace_table>();
    const char* status = nullptr;
    if (index <= 2) {
      const cglab_ray ray = get_ray(in);
      int hit = 0;
      double distance = 0;
      if (index == 0) {
        const cglab_sphere s = get_sphere(in);
        status = t.intersect_sphere(&ray, &s, &hit, &distance);
      } else if (index == 1) {
        const cglab_plane p = get_plane(in);
        status = t.intersect_plane(&ray, &p, &hit, &distance);
      } else {
        const cglab_triangle tri = get_triangle(in);
        status = t.intersect_triangle(&ray, &tri, &hit, &distance);
      }
      out.put(hit != 0 ? 1 : 0).put(distance);
    } else if (index == 3) {
      cglab_shading s;
      s.point = get_vec3(in);
      s.normal = get_vec3(in);
      s.view = get_vec3(in);
      s.material.ka = get_vec3(in);
      s.material.kd = get_vec3(in);
      s.material.ks = get_vec3(in);
      s.material.shininess = in.get();
      s.ambient = get_vec3(in);
      const auto lights = get_list(in, get_light);
      const auto spheres = get_list(in, get_sphere);
      const auto planes = get_list(in, get_plane);
      const auto triangles = get_list(in, get_triangle);
      s.lights = lights.data();
      s.light_count = int(lights.size());
      s.spheres = spheres.data();
      s.sphere_count = int(spheres.size());
      s.planes = planes.data();
      s.plane_count = int(planes.size());
      s.triangles = triangles.data();
      s.triangle_count = int(triangles.size());
      cglab_vec3 color{0, 0, 0};
      status = t.illuminate(&s, &color);
      put_vec3(out, color);
    } else if (index == 4) {
      const cglab_vec3 d = get_vec3(in), n = get_vec3(in);
      cglab_vec3 r{0, 0, 0};
      status = t.reflect(&d, &n, &r);
      put_vec3(out, r);
    } else {
      const cglab_vec3 d = get_vec3(in), n = get_vec3(in);
      const double eta = in.get();
      int total_internal = 0;
      cglab_vec3 r{0, 0, 0};
      status = t.refract(&d, &n, eta, &total_internal, &r);
      out.put(total_internal != 0 ? 1 : 0);
      put_vec3(out, r);
    }
    return status;
  }

  static cglab_obstacle get_obstacle(WireReader& in) {
    cglab_obstacle o;
    o.center = get_vec3(in);
    o.radius = in.get();
    return o;
  }

  const char* particles(int index, WireReader& in, WireWriter& out) {
    const auto& t = table<cglab_particles_table>();
    if (index <= 1) {
      cglab_particle_parameters q;
      q.dt = in.get();
      q.k1 = in.get();
      q.k2 = in.get();
      q.restitution = in.get();
      q.wind = get_vec3(in);
      q.attractor = get_vec3(in);
      const auto obstacles = get_list(in, get_obstacle);
      q.obstacles = obstacles.data();
      q.obstacle_count = int(obstacles.size());
      cglab_particle particle;
      particle.p = get_vec3(in);
      particle.v = get_vec3(in);
      particle.mass = in.get();
      const char* status = (index == 0 ? t.euler_step : t.bounce)(&q, &particle);
      put_vec3(out, particle.p);
      put_vec3(out, particle.v);
      out.put(particle.mass);
      return status;
    }
    const int dimension = in.get_int(), steps = in.get_int();
    if (dimension < 1 || dimension > 64 || steps < 1 || steps > 1000000) throw std::runtime_error("bad sizes");
    std::vector<double> geometry(4 * std::size_t(dimension));
    in.get(geometry.data(), geometry.size());
    std::vector<double> samples((std::size_t(steps) + 1) * std::size_t(dimension), 0.0);
    const char* status = t.bezier_samples(geometry.data(), dimension, steps, samples.data());
    out.put(samples.data(), samples.size());
    return status;
  }

  Lab lab_;
  const void* table_;
};

int run(int argc, char** argv) {
  // Answers go to the original standard output; the student's printf goes to standard error.
  const int answers = dup(1);
  dup2(2, 1);
  rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  auto refuse = [&](const std::string& why) {
    Frame reply;
    reply.kind = static_cast<std::uint32_t>(Reply::invalid);
    reply.text = why.substr(0, kMaxFrameText);
    write_frame(answers, reply);
    return 1;
  };
  if (argc != 4) return refuse("usage: cglab-exercise-runner LAB LIBRARY MEMORY_MIB");
  const auto lab = parse_lab(argv[1]);
  if (!lab) return refuse(std::string("unknown lab '") + argv[1] + "'");
  const long long memory_mib = std::atoll(argv[3]);
#if defined(__SANITIZE_ADDRESS__)
  const bool address_sanitizer = true;  // ASan reserves terabytes of address space: no RLIMIT_AS
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  const bool address_sanitizer = true;
#else
  const bool address_sanitizer = false;
#endif
#else
  const bool address_sanitizer = false;
#endif
  if (memory_mib > 0 && !address_sanitizer) {
    const rlim_t bytes = static_cast<rlim_t>(memory_mib) << 20;
    rlimit memory{bytes, bytes};
    setrlimit(RLIMIT_AS, &memory);
  }
  void* library = dlopen(argv[2], RTLD_NOW | RTLD_LOCAL);
  if (!library) return refuse(std::string("cannot load the library: ") + dlerror());
  const std::string symbol = std::string("cglab_") + lab_name(*lab) + "_exercises";
  using TableFunction = const void* (*)(int);
  auto table_function = reinterpret_cast<TableFunction>(dlsym(library, symbol.c_str()));
  if (!table_function) return refuse("the library exports no " + symbol + "(int abi_version)");
  const void* table = table_function(CGLAB_EXERCISE_ABI_VERSION);
  if (!table)
    return refuse(symbol + "(" + std::to_string(CGLAB_EXERCISE_ABI_VERSION) +
                  ") returned NULL: the library was built for another version of cglab/exercise.h");
  Runner runner(*lab, table);
  Frame hello;
  hello.values = runner.available();
  if (!write_frame(answers, hello)) return 1;
  Frame request;
  while (read_frame(0, request, -1)) {
    Frame reply;
    try {
      const bool batch = (request.kind & kBatchRequest) != 0;
      reply = runner.call(static_cast<int>(request.kind & ~kBatchRequest), request.values, batch);
    } catch (const std::exception& e) {  // a malformed request (the wire's own checks)
      reply = Frame{static_cast<std::uint32_t>(Reply::invalid), e.what(), {}};
    }
    if (!write_frame(answers, reply)) return 1;
  }
  return 0;
}

}  // namespace
}  // namespace cglab::exercise

// Under AddressSanitizer (the asan preset) a student's crash must still end the runner by its signal,
// as in a plain build, so that cglab reports "crashed (signal 11, ...)": ASan's own SEGV, SIGBUS
// and SIGFPE handlers would turn it into a report and exit status 1. A plain build never calls it.
extern "C" const char* __asan_default_options();
extern "C" const char* __asan_default_options() { return "handle_segv=0:handle_sigbus=0:handle_sigfpe=0"; }

int main(int argc, char** argv) { return cglab::exercise::run(argc, argv); }
