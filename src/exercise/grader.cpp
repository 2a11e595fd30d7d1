// The grader's frame (grader.h): the battery or the case file, one child process for the whole
// run, each case against its deadline, the report and Gradescope's results.json.
#include "exercise/grader.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/json.h"
#include "exercise/wire.h"

namespace cglab::exercise {

std::vector<double> StudentCalls::call(const char* function, std::vector<double> arguments) {
  const int index = function_index(library_.lab(), function);
  CallOutcome outcome = library_.call(index, std::move(arguments), deadline_ms_);
  if (outcome.kind == CallOutcome::Kind::missing)
    throw CaseFailure{std::string(function) + ": not implemented (not in the library's table)"};
  if (!outcome.done()) throw CaseFailure{std::string(function) + ": " + outcome.describe()};
  for (double v : outcome.values)
    if (!std::isfinite(v)) throw CaseFailure{std::string(function) + " returned NaN or infinity"};
  return std::move(outcome.values);
}

double CaseLine::number(std::size_t index) const { return input.number(line, index, "a number"); }

long long CaseLine::integer(std::size_t index, long long min, long long max) const {
  return input.integer(line, index, "an integer", min, max);
}

void CaseLine::expect(std::size_t tokens, const char* usage) const {
  if (count != tokens)
    input.fail(line.number, "expected '" + std::string(usage) + "' (" + std::to_string(tokens - 1) + " values after " +
                                std::string(keyword()) + "), found " + std::to_string(count - 1));
}

std::string CaseLine::where() const { return input.name() + ":" + std::to_string(line.number); }

const LabBattery& battery(Lab lab) {
  switch (lab) {
    case Lab::raster:
      return raster_battery();
    case Lab::rotations:
      return rotations_battery();
    case Lab::flight:
      return flight_battery();
    case Lab::raytrace:
      return raytrace_battery();
    case Lab::particles:
      return particles_battery();
  }
  return raster_battery();
}

std::vector<GradeCase> grade_cases(const GradeOptions& options) {
  const LabBattery& lab = battery(options.lab);
  std::vector<GradeCase> cases;
  if (options.cases_file.empty()) {
    lab.spec_cases(cases);
    Rng rng(options.seed);
    lab.random_cases(cases, rng);
    return cases;
  }
  TextLimits limits;
  limits.max_bytes = std::size_t(16) << 20;
  limits.max_line_bytes = std::size_t(1) << 16;
  limits.max_tokens = 512;
  TextInput input = TextInput::open(options.cases_file, limits);
  std::any file_state;
  while (const InputLine* line = input.next()) {
    std::size_t count = line->tokens.size();
    double points = 1;
    if (count >= 3 && line->tokens[count - 2] == "points") {
      points = input.number(*line, count - 1, "the case's points");
      if (points <= 0) input.fail(line->number, "points must be > 0");
      count -= 2;
    }
    const CaseLine case_line{input, *line, count, file_state};
    const std::size_t before = cases.size();
    if (!lab.file_case(cases, case_line))
      input.fail(line->number, "unknown case " + quote_token(line->tokens[0]) + " for " + lab_name(options.lab) +
                                   " (expected: " + lab.keywords + ")");
    for (std::size_t i = before; i < cases.size(); ++i) cases[i].points = points;
  }
  if (cases.empty()) throw Error(options.cases_file + ": no cases");
  return cases;
}

GradeReport grade(const GradeOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  GradeReport report;
  report.lab = options.lab;
  const std::vector<GradeCase> cases = grade_cases(options);
  StudentLibrary library({options.lab, options.library, options.runner, options.memory_mib});
  if (!library.loads()) report.load_error = library.load_error();
  for (const GradeCase& c : cases) {
    CaseResult result{c.name, 0, c.points, "passed"};
    if (!report.load_error.empty()) {
      result.output = "the library could not be used: " + report.load_error;
    } else {
      StudentCalls calls(library, monotonic_ms() + static_cast<long long>(options.case_seconds * 1000));
      try {
        c.check(calls);
        result.score = c.points;
      } catch (const CaseFailure& failure) {
        result.output = failure.message;
      } catch (const Error& error) {  // a malformed answer from the child
        result.output = error.what();
      }
    }
    report.cases.push_back(std::move(result));
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

double GradeReport::score() const {
  double s = 0;
  for (const auto& c : cases) s += c.score;
  return s;
}

double GradeReport::max_score() const {
  double s = 0;
  for (const auto& c : cases) s += c.max_score;
  return s;
}

bool GradeReport::all_passed() const {
  for (const auto& c : cases)
    if (!c.passed()) return false;
  return load_error.empty() && !cases.empty();
}

std::string results_json(const GradeReport& report) {
  JsonWriter json;
  json.begin_object();
  json.key("score").value(report.score());
  json.key("execution_time").value(report.seconds);
  json.key("tests").begin_array();
  for (const auto& c : report.cases) {
    json.begin_object();
    json.key("name").value(c.name);
    json.key("score").value(c.score);
    json.key("max_score").value(c.max_score);
    json.key("output").value(c.output);
    json.end_object();
  }
  json.end_array();
  json.end_object();
  return json.str() + "\n";
}

std::string text_report(const GradeReport& report) {
  std::string out;
  if (!report.load_error.empty()) out += "cglab: the library could not be used: " + report.load_error + "\n";
  for (const auto& c : report.cases)
    out += std::string(c.passed() ? "PASS " : "FAIL ") + number_text(c.score) + "/" + number_text(c.max_score) + "  " +
           c.name + (c.passed() ? "" : ": " + c.output) + "\n";
  int passed = 0;
  for (const auto& c : report.cases) passed += c.passed() ? 1 : 0;
  out += std::string(lab_name(report.lab)) + ": " + std::to_string(passed) + " of " +
         std::to_string(report.cases.size()) + " cases passed, score " + number_text(report.score()) + " of " +
         number_text(report.max_score()) + "\n";
  return out;
}

std::string number_text(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9g", v == 0 ? 0.0 : v);
  return buffer;
}

std::string vector_text(const double* v, int n) {
  std::string out = "(";
  for (int i = 0; i < n; ++i) out += (i ? ", " : "") + number_text(v[i]);
  return out + ")";
}

bool close_enough(double student, double reference, double tolerance) {
  return std::abs(student - reference) <= tolerance * std::max(1.0, std::abs(reference));
}

std::string vec_text(const Vec3d& v) {
  const double values[3] = {v.x, v.y, v.z};
  return vector_text(values, 3);
}

void put_matrix(std::vector<double>& out, const Mat4d& m) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out.push_back(m(r, c));
}

Mat4d get_matrix(const std::vector<double>& values, std::size_t offset) {
  if (values.size() < offset + 16) throw Error("exercise: a matrix is missing from the answer");
  Mat4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = values[offset + std::size_t(r * 4 + c)];
  return m;
}

std::string matrix_mismatch(const Mat4d& student, const Mat4d& reference, double tolerance) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (!close_enough(student(r, c), reference(r, c), tolerance))
        return "row " + std::to_string(r) + ", column " + std::to_string(c) + " is " + number_text(student(r, c)) +
               ", the rule gives " + number_text(reference(r, c));
  return {};
}

}  // namespace cglab::exercise
