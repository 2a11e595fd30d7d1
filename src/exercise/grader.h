// `cglab grade LAB --student LIB.so` (docs/exercises.md): a battery of cases per lab — the spec's
// own cases and seeded random ones, or an instructor's case file — each run on the student's
// library (in its child process, student_library.h) and on cglab's reference, compared with the
// spec's tolerance, worth its points, and explained in one line where it fails.
#pragma once

#include <any>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/math/mat.h"
#include "core/rng.h"
#include "core/text_input.h"
#include "exercise/exercise_catalog.h"
#include "exercise/student_library.h"

namespace cglab::exercise {

// A case fails by throwing this with its one-line explanation.
struct CaseFailure {
  std::string message;
};

// What a case's check works with: the student's library and the case's deadline.
class StudentCalls {
 public:
  StudentCalls(StudentLibrary& library, long long deadline_ms) : library_(library), deadline_ms_(deadline_ms) {}
  // Calls the named function of the lab; any outcome but done (not implemented, a crash, a hang,
  // an exception, a non-finite result) throws CaseFailure naming the function.
  std::vector<double> call(const char* function, std::vector<double> arguments);

 private:
  StudentLibrary& library_;
  long long deadline_ms_;
};

struct GradeCase {
  std::string name;  // "triangle 3 (flat bottom)"
  double points = 1;
  std::function<void(StudentCalls&)> check;  // throws CaseFailure on a mismatch
};

// One line of an instructor's case file, its trailing `points N` taken off.
struct CaseLine {
  TextInput& input;
  const InputLine& line;
  std::size_t count;     // tokens without `points N`
  std::any& file_state;  // what a lab's earlier lines of this file set (lights, parameters)
  std::string_view keyword() const { return line.tokens[0]; }
  double number(std::size_t index) const;
  long long integer(std::size_t index, long long min, long long max) const;
  // Fails (FILE:LINE) unless the line has exactly `tokens` tokens; usage is the line's form.
  void expect(std::size_t tokens, const char* usage) const;
  // "cases.txt:12"
  std::string where() const;
};

// Each lab's battery (grade_LAB.cpp).
struct LabBattery {
  void (*spec_cases)(std::vector<GradeCase>& cases);
  void (*random_cases)(std::vector<GradeCase>& cases, Rng& rng);
  // Adds the case of one line; false when its keyword is not one of the lab's.
  bool (*file_case)(std::vector<GradeCase>& cases, const CaseLine& line);
  const char* keywords;  // for the error message: "triangle"
};
const LabBattery& raster_battery();
const LabBattery& rotations_battery();
const LabBattery& flight_battery();
const LabBattery& raytrace_battery();
const LabBattery& particles_battery();
const LabBattery& battery(Lab lab);

struct GradeOptions {
  Lab lab = Lab::raster;
  std::string library;
  std::string runner;           // empty: beside the executable
  std::uint64_t seed = 1;       // the random cases
  std::string cases_file;       // non-empty: grade this file's cases instead of the battery
  double case_seconds = 2;      // time limit of one case
  long long memory_mib = 1024;  // address-space limit of the student's process
};

struct CaseResult {
  std::string name;
  double score = 0, max_score = 1;
  std::string output;  // "passed", or the first mismatch in one line
  bool passed() const { return score == max_score; }
};

struct GradeReport {
  Lab lab = Lab::raster;
  std::vector<CaseResult> cases;
  double seconds = 0;
  std::string load_error;  // non-empty: the library could not be used at all
  double score() const;
  double max_score() const;
  bool all_passed() const;
};

// The cases `grade` runs (the battery, or the file's cases; throws cglab::Error FILE:LINE for a
// bad case file).
std::vector<GradeCase> grade_cases(const GradeOptions& options);
GradeReport grade(const GradeOptions& options);
// Gradescope's results.json: {"score", "execution_time", "tests": [{"name", "score", "max_score", "output"}]}.
std::string results_json(const GradeReport& report);
// One line per case, then the total.
std::string text_report(const GradeReport& report);

// Helpers the batteries share: numbers as reports print them, and the tolerance test.
std::string number_text(double v);                                      // %.9g
std::string vector_text(const double* v, int n);                        // (a, b, c)
bool close_enough(double student, double reference, double tolerance);  // |a−b| ≤ tol·max(1, |b|)
std::string vec_text(const Vec3d& v);
// Matrices travel row-major (include/cglab/exercise.h).
void put_matrix(std::vector<double>& out, const Mat4d& m);
Mat4d get_matrix(const std::vector<double>& values, std::size_t offset);
// Empty when every element is within tolerance; else "row R, column C is S, the rule gives X".
std::string matrix_mismatch(const Mat4d& student, const Mat4d& reference, double tolerance);

}  // namespace cglab::exercise
