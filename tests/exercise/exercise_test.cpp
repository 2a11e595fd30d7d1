// The grader against students' libraries written from the spec (tests/exercise/students/): the
// correct ones score full marks, each wrong one loses exactly the cases its mistake touches (an
// instructor's case file of cases chosen to tell them apart) with the first divergence named, and
// libraries that crash, hang, return NaN or exit fail within the time limit with a report while
// the grader goes on (docs/exercises.md).
#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <set>
#include <string>

#include "support/json_reader.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace {

using cglab::testing::Json;
using cglab::testing::JsonParser;
using cglab::testing::read_whole_file;
using cglab::testing::run_cglab;
using cglab::testing::ScratchFolder;
using cglab::testing::write_whole_file;

std::string student(const std::string& lab, int bug) {
  return std::string(CGLAB_STUDENT_DIR) + "/libstudent_" + lab + "_" + std::to_string(bug) + ".so";
}

struct Graded {
  int status = -1;
  std::string out, err;
  Json results;
  // The case-file lines of the failed cases ("FILE:LINE kind" names).
  std::set<int> failed_lines() const {
    std::set<int> lines;
    const std::regex line_number(":([0-9]+) ");
    for (const auto& test : results["tests"].array) {
      std::smatch m;
      if (test["score"].number < test["max_score"].number && std::regex_search(test["name"].string, m, line_number))
        lines.insert(std::stoi(m[1]));
    }
    return lines;
  }
  std::string output_of_line(int line) const {
    for (const auto& test : results["tests"].array)
      if (test["name"].string.find(":" + std::to_string(line) + " ") != std::string::npos) return test["output"].string;
    return {};
  }
};

Graded grade(const ScratchFolder& tmp, const std::string& lab, const std::string& library,
             const std::string& extra = "") {
  const std::string json = tmp.at("results.json");
  std::remove(json.c_str());
  const auto r =
      run_cglab("grade " + lab + " --student '" + library + "' --json '" + json + "' -q " + extra, tmp.at("run"));
  Graded g{r.status, r.out, r.err, {}};
  const std::string text = read_whole_file(json);
  if (!text.empty()) g.results = JsonParser::parse(text);
  return g;
}

double sum_of(const Json& results, const char* key) {
  double s = 0;
  for (const auto& t : results["tests"].array) s += t[key].number;
  return s;
}

class CorrectStudent : public ::testing::TestWithParam<const char*> {};

TEST_P(CorrectStudent, GradesFullMarksOnTheBatteryAndAnotherSeed) {
  const ScratchFolder tmp("cglab-grade");
  for (const char* seed : {"", "--seed 77"}) {
    const Graded g = grade(tmp, GetParam(), student(GetParam(), 0), seed);
    EXPECT_EQ(g.status, 0) << g.out << g.err;
    ASSERT_GT(g.results["tests"].size(), 10u);
    EXPECT_EQ(g.results["score"].number, sum_of(g.results, "max_score"));
    EXPECT_EQ(g.results["score"].number, sum_of(g.results, "score"));
    EXPECT_GE(g.results["execution_time"].number, 0);
    for (const auto& t : g.results["tests"].array) EXPECT_EQ(t["output"].string, "passed") << t["name"].string;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryLab, CorrectStudent,
                         ::testing::Values("raster", "rotations", "flight", "raytrace", "particles"));

struct WrongStudent {
  const char* lab;
  int bug;
  std::set<int> failed_lines;  // of the lab's case file
  const char* named;           // what the first failed case's report says
};

// Case files whose cases tell the three mistakes of each lab apart (the line numbers count).
const char* case_file(const std::string& lab) {
  if (lab == "raster")
    return "# x = 5 is a vertical left edge: xL is a whole number on every line\n"
           "triangle 32 24  5 2  5 20  25 11  255 0 0  0 255 0  0 0 255\n"
           "triangle 32 24  3 2  28 9  10 21  255 0 0  0 255 0  0 0 255\n"
           "triangle 32 24  3 2  28 9  10 21  90 140 200  90 140 200  90 140 200\n"
           "triangle 32 24  5 2  5 40  25 11  80 80 80  80 80 80  80 80 80 points 3\n";
  if (lab == "rotations")
    return "sequence local-matrix +X\n"
           "sequence local-matrix +X +Y\n"
           "sequence local-matrix +Z +Z +Z\n"
           "sequence world-matrix +X +Y\n"
           "sequence euler +X +Y -Z\n"
           "sequence euler +X +X\n"
           "euler-matrix 10 20 30\n"
           "matrix-to-gl 1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1\n"
           "matrix-to-gl 0.8660254037844386 -0.5 0 0  0.5 0.8660254037844386 0 0  0 0 1 0  0 0 0 1\n"
           "sequence quaternion +X +Y\n";
  if (lab == "flight")
    return "camera 35 0 13 follow  1 2 3  0 0 0\n"
           "camera 35 18 13 follow  1 2 3  0 0 0\n"
           "camera 35 18 13 follow  1 2 3  30 0 0\n"
           "camera 35 0 13 chase  1 2 3  30 10 0\n"
           "shadow 1 7.5 3.5 0\n"
           "shadow 1 7.5 3.5 -1\n";
  if (lab == "raytrace")
    return "hit-sphere 0 0 0  0 0 -1  0 0 -5 1\n"
           "hit-sphere 0 0 -5  0.2 0.1 -1  0 0 -5 1.5\n"
           "hit-sphere 0 0 0  0 1 -1  0 -2 -5 1\n"
           "plane 0 1 0 0\n"
           "light 0.5 6 0.5  1 1 1\n"
           "sphere 0.5 3 0.5 1\n"
           "shade 0.5 0 0.5  0 1 0  0.5 2 3  0.1 0.1 0.1  0.6 0.5 0.4  0.4 0.4 0.4  2  0.2 0.2 0.2\n"
           "shade 0.5 0 0.5  0 1 0  0.5 2 3  0.1 0.1 0.1  0.6 0.5 0.4  0 0 0  2  0.2 0.2 0.2\n"
           "clear\n"
           "plane 0 1 0 0\n"
           "light 2 6 3  1 1 1\n"
           "shade 0.5 0 0.5  0 1 0  0 3 8  0.1 0.1 0.1  0.6 0.5 0.4  0.4 0.4 0.4  20  0.2 0.2 0.2\n"
           "reflect 1 -1 0  0 1 0\n"
           "refract 1 -1 0  0 1 0  0.6666666666666666\n"
           "refract 1 -1 0  0 1 0  1\n";
  return "set wind 0 0 0\n"
         "step -2 0 0  2.5 3 0  1\n"
         "set wind 0.5 0 0\n"
         "step -2 0 0  2.5 3 0  1\n"
         "obstacle 0 0 0 1\n"
         "bounce 0.6 0.5 0  -1 -0.2 0.3  1\n"
         "bounce 0.6 0.5 0  1 0.2 0  1\n"
         "bezier 10 1  0 0 3 4\n"
         "bezier 10 1  0 1 3 4\n";
}

class WrongStudents : public ::testing::TestWithParam<WrongStudent> {};

TEST_P(WrongStudents, LoseExactlyTheCasesTheirMistakeTouches) {
  const WrongStudent& w = GetParam();
  const ScratchFolder tmp("cglab-grade");
  write_whole_file(tmp.at("cases.txt"), case_file(w.lab));
  const Graded correct = grade(tmp, w.lab, student(w.lab, 0), "--cases '" + tmp.at("cases.txt") + "'");
  EXPECT_EQ(correct.status, 0) << correct.out << correct.err;
  EXPECT_TRUE(correct.failed_lines().empty());
  const Graded g = grade(tmp, w.lab, student(w.lab, w.bug), "--cases '" + tmp.at("cases.txt") + "'");
  EXPECT_EQ(g.status, 1) << g.out << g.err;
  EXPECT_EQ(g.failed_lines(), w.failed_lines) << g.out;
  const std::string first = g.output_of_line(*w.failed_lines.begin());
  EXPECT_NE(first.find(w.named), std::string::npos) << first;
  EXPECT_NE(g.out.find("FAIL 0/"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    EveryLab, WrongStudents,
    ::testing::Values(WrongStudent{"raster", 1, {3, 4}, "the rule gives"}, WrongStudent{"raster", 2, {3}, "has colour"},
                      WrongStudent{"raster", 3, {2, 3, 4}, "scan line y=20 covers nothing, the rule gives 5..5"},
                      WrongStudent{"rotations", 1, {2}, "local-matrix: after input 2 (+Y) of +X +Y"},
                      WrongStudent{"rotations", 2, {5, 7}, "the matrix GL is given has row 0"},
                      WrongStudent{"rotations", 3, {1, 2, 3, 4, 9}, "the matrix GL is given has row"},
                      WrongStudent{"flight", 1, {2, 3}, "C = Rd Re Td (azimuth 35, elevation 18"},
                      WrongStudent{"flight", 2, {3}, "T (the helicopter's position only"},
                      WrongStudent{"flight", 3, {6}, "ground y = -1"},
                      WrongStudent{"raytrace", 1, {2}, "misses the sphere, the rule gives a hit"},
                      WrongStudent{"raytrace", 2, {7}, "light 0 is hidden (shadow)"},
                      WrongStudent{"raytrace", 3, {14}, "refract(d = "},
                      WrongStudent{"particles", 1, {4}, "the drag -(k2/m)(v - v_wind)"},
                      WrongStudent{"particles", 2, {7}, "no obstacle applies"},
                      WrongStudent{"particles", 3, {9}, "sample j = 1"}),
    [](const auto& info) { return std::string(info.param.lab) + "Bug" + std::to_string(info.param.bug); });

TEST(Grade, FloorForCeilIsExplainedWithTheRulesNumbers) {
  const ScratchFolder tmp("cglab-grade");
  const Graded g = grade(tmp, "raster", student("raster", 1));
  EXPECT_EQ(g.status, 1);
  EXPECT_TRUE(
      std::regex_search(g.out, std::regex("triangle 1 \\(general, the middle vertex on the right\\): scan line "
                                          "y=[0-9]+ covers x=[0-9]+\\.\\.[0-9]+, the rule gives [0-9]+\\.\\.[0-9]+: "
                                          "ceil\\(xL\\)=ceil\\([0-9.]+\\)=[0-9]+")))
      << g.out;
}

struct Misbehaving {
  int behavior;
  const char* name;
  const char* report;
};

class MisbehavingStudents : public ::testing::TestWithParam<Misbehaving> {};

TEST_P(MisbehavingStudents, FailWithinTheTimeLimitAndTheGraderReports) {
  const ScratchFolder tmp("cglab-grade");
  write_whole_file(tmp.at("cases.txt"),
                   "triangle 16 16  1 1  14 3  6 12  255 0 0  0 255 0  0 0 255\n"
                   "triangle 16 16  2 2  12 2  7 9  9 9 9  9 9 9  9 9 9\n");
  const auto started = std::chrono::steady_clock::now();
  const Graded g =
      grade(tmp, "raster",
            std::string(CGLAB_STUDENT_DIR) + "/libstudent_misbehaving_" + std::to_string(GetParam().behavior) + ".so",
            "--time-limit 0.5 --cases '" + tmp.at("cases.txt") + "'");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(g.status, 1) << g.out << g.err;
  ASSERT_EQ(g.results["tests"].size(), 2u) << g.out << g.err;
  EXPECT_EQ(g.results["score"].number, 0);
  for (const auto& t : g.results["tests"].array)
    EXPECT_NE(t["output"].string.find(GetParam().report), std::string::npos) << t["output"].string;
  EXPECT_LT(seconds, 10);
}

INSTANTIATE_TEST_SUITE_P(Raster, MisbehavingStudents,
                         ::testing::Values(Misbehaving{1, "Crash", "scan_convert_triangle: crashed (signal 11"},
                                           Misbehaving{2, "Hang", "scan_convert_triangle: did not finish in time"},
                                           Misbehaving{3, "NaN", "scan_convert_triangle returned NaN"},
                                           Misbehaving{4, "Exit", "scan_convert_triangle: exited with status 3"},
                                           Misbehaving{5, "Throw",
                                                       "scan_convert_triangle: threw an exception: vertex "}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Grade, ALibraryOfAnotherLabGradesZeroWithTheReason) {
  const ScratchFolder tmp("cglab-grade");
  const Graded g = grade(tmp, "flight", student("raster", 0));
  EXPECT_EQ(g.status, 1);
  EXPECT_EQ(g.results["score"].number, 0);
  EXPECT_NE(g.results["tests"][0]["output"].string.find("exports no cglab_flight_exercises"), std::string::npos);
}

TEST(Grade, BadCaseFileIsAUsageErrorAtItsLine) {
  const ScratchFolder tmp("cglab-grade");
  write_whole_file(tmp.at("cases.txt"), "# mine\ntriangle 32 24 1 2 3\n");
  auto r = run_cglab("grade raster --student '" + student("raster", 0) + "' --cases '" + tmp.at("cases.txt") + "'",
                     tmp.at("run"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cases.txt:2: expected 'triangle W H"), std::string::npos) << r.err;
  write_whole_file(tmp.at("cases.txt"), "sphere 1 2 3 4\n");
  r = run_cglab("grade raster --student '" + student("raster", 0) + "' --cases '" + tmp.at("cases.txt") + "'",
                tmp.at("run"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cases.txt:1: unknown case 'sphere' for raster (expected: triangle)"), std::string::npos)
      << r.err;
}

TEST(Grade, UsageErrors) {
  const ScratchFolder tmp("cglab-grade");
  auto r = run_cglab("grade rastr --student x.so", tmp.at("run"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("did you mean 'raster'"), std::string::npos) << r.err;
  r = run_cglab("grade raster", tmp.at("run"));
  EXPECT_EQ(r.status, 2);
  r = run_cglab("grade raster --student '" + tmp.at("none.so") + "'", tmp.at("run"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no such file"), std::string::npos);
  r = run_cglab("grade raster --student '" + student("raster", 0) + "' --seed x", tmp.at("run"));
  EXPECT_EQ(r.status, 2);
}

TEST(Grade, PointsOfACaseFileLineAreItsMaxScore) {
  const ScratchFolder tmp("cglab-grade");
  write_whole_file(tmp.at("cases.txt"), case_file("raster"));
  const Graded g = grade(tmp, "raster", student("raster", 3), "--cases '" + tmp.at("cases.txt") + "'");
  ASSERT_EQ(g.results["tests"].size(), 4u);
  EXPECT_EQ(g.results["tests"][3]["max_score"].number, 3);
  EXPECT_EQ(g.results["tests"][3]["score"].number, 3);
  EXPECT_EQ(g.results["score"].number, 3);  // only line 5 passes
}

}  // namespace
