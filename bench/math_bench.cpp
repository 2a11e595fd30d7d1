// Google Benchmark of core/math's hot operations: Mat4×Mat4, Mat4×Vec4 and
// quaternion×quaternion in float and double, plus the general inverse and two conversions for
// scale. Inputs go through DoNotOptimize every iteration so nothing is constant-folded; each loop
// measures one independent operation (throughput), with the result consumed.
#include <benchmark/benchmark.h>

#include "core/math/mat.h"
#include "core/math/quat.h"
#include "core/math/rotation.h"

namespace cglab {
namespace {

template <typename T> Mat4<T> sample_matrix(T seed) {
  return (translation(Vec3<T>(seed, 2, 3)) * rotation_axis_angle(Vec3<T>(1, seed, 3), T(0.7)) *
          scale(Vec3<T>(1, 2, seed)));
}

template <typename T> void mat4_times_mat4(benchmark::State& state) {
  Mat4<T> a = sample_matrix(T(1.5)), b = sample_matrix(T(-0.5));
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    Mat4<T> c = a * b;
    benchmark::DoNotOptimize(c);
  }
}

template <typename T> void mat4_times_vec4(benchmark::State& state) {
  Mat4<T> a = sample_matrix(T(1.5));
  Vec4<T> v(1, 2, 3, 1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(v);
    Vec4<T> r = a * v;
    benchmark::DoNotOptimize(r);
  }
}

template <typename T> void quat_times_quat(benchmark::State& state) {
  Quaternion<T> a = Quaternion<T>::from_axis_angle({1, 2, 3}, T(0.3)),
                b = Quaternion<T>::from_axis_angle({-1, 0, 2}, T(1.1));
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    Quaternion<T> c = a * b;
    benchmark::DoNotOptimize(c);
  }
}

void mat4_inverse(benchmark::State& state) {
  Mat4d a = sample_matrix(1.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    Mat4d c = inverse(a);
    benchmark::DoNotOptimize(c);
  }
}

void quaternion_from_matrix(benchmark::State& state) {
  Mat3d r = rotation3_axis_angle(Vec3d(1, 2, 3), 2.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    Quatd q = from_matrix(r);
    benchmark::DoNotOptimize(q);
  }
}

void xyz_fixed_from_rotation_matrix(benchmark::State& state) {
  Mat3d r = rotation3_axis_angle(Vec3d(1, 2, 3), 2.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    XyzFixedd a = xyz_fixed_from_matrix(r);
    benchmark::DoNotOptimize(a);
  }
}

BENCHMARK(mat4_times_mat4<float>)->Name("Mat4f*Mat4f");
BENCHMARK(mat4_times_mat4<double>)->Name("Mat4d*Mat4d");
BENCHMARK(mat4_times_vec4<float>)->Name("Mat4f*Vec4f");
BENCHMARK(mat4_times_vec4<double>)->Name("Mat4d*Vec4d");
BENCHMARK(quat_times_quat<float>)->Name("Quatf*Quatf");
BENCHMARK(quat_times_quat<double>)->Name("Quatd*Quatd");
BENCHMARK(mat4_inverse)->Name("inverse(Mat4d)");
BENCHMARK(quaternion_from_matrix)->Name("from_matrix(Mat3d)");
BENCHMARK(xyz_fixed_from_rotation_matrix)->Name("xyz_fixed_from_matrix(Mat3d)");

}  // namespace
}  // namespace cglab

BENCHMARK_MAIN();
