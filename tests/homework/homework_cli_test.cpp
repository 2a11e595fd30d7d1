// The real program, `cglab homework`: --json prints the contract object with the hand-derived
// values (homework_expected.h), text mode prints the worked answers, --help works, and an unknown
// flag is a usage error (exit 2), not a crash; --questions prints every question and no answer;
// --figure writes the figure atomically and says where.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "core/image.h"
#include "homework/homework.h"
#include "homework/homework_figure.h"
#include "homework/homework_report.h"
#include "homework_expected.h"
#include "support/run_command.h"
#include "support/scratch_folder.h"

namespace cglab::homework {
namespace {

using test::check_contract_json;

std::string run(const std::string& args, int* status) {
  const auto r = cglab::testing::run_cglab(args, ::testing::TempDir() + "homework_cli");
  *status = r.status;
  return r.out;
}

TEST(HomeworkCli, JsonOutputParsesAndHoldsTheAnswers) {
  int status = -1;
  const std::string out = run("homework --json", &status);
  ASSERT_EQ(status, 0);
  check_contract_json(out);
}

TEST(HomeworkCli, TextHelpAndBadFlags) {
  int status = -1;
  const std::string text = run("homework", &status);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(text, worked_text(solve()));
  run("homework --help", &status);
  EXPECT_EQ(status, 0);
  run("homework --nonsense", &status);
  EXPECT_EQ(status, 2);
}

// Every question of the spec's written homework, by its own words, and none of the answers (the
// hand-derived numbers of homework_expected.h as the worked text prints them).
TEST(HomeworkCli, QuestionsWithoutAnswers) {
  int status = -1;
  const std::string text = run("homework --questions", &status);
  ASSERT_EQ(status, 0);
  for (const char* question :
       {"P0 = (8, 3, 3), P1 = (20, 3, -3), P2 = (8, 12, 3)", "1) Compute the vectors vA = P1 - P0 and vB = P2 - P0",
        "2) Use a cross product", "pointing toward the reader", "3) Show that n is perpendicular",
        "4) Normalize n, vA, and vB", "5) Assume coordinates are extended to homogeneous coordinates",
        "(T * P1) lies on the origin", "6) Apply the transform to all three points", "7) Describe a rotation",
        "fall on the Z axis", "a) a homogeneous transform (16 numbers)", "b) X-Y-Z fixed axis angles",
        "c) an equivalent angle-axis", "d) an exponential map", "e) a quaternion (4 numbers)",
        "8) Apply the rotation to the three translated points",
        "9) What would have happened if the rotation had been applied before the translation"})
    EXPECT_NE(text.find(question), std::string::npos) << question;
  // |vA| = √180, n = (54, 0, 108), n̂ = (0.447…, 0, 0.894…), T's −20, P0' = (−12, 0, 6), θ = 63.43°,
  // 6√5 = 13.416…, cos θ/2 = 0.8506…, T·R·P0's x = 14/√5 − 20 = −13.739…
  for (const char* answer :
       {"13.416", "54", "108", "0.447", "0.894", "-20", "-12", "63.43", "26.56", "0.850", "-13.73", "sqrt"})
    EXPECT_EQ(text.find(answer), std::string::npos) << answer;
  EXPECT_EQ(text.find("vA = (12"), std::string::npos);
}

TEST(HomeworkCli, FigureIsWrittenAtomicallyAndSaid) {
  const cglab::testing::ScratchFolder dir("homework_figure");
  const auto written = cglab::testing::run_cglab("homework --figure '" + dir.at("f.png") + "'", dir.at("run"));
  ASSERT_EQ(written.status, 0) << written.err;
  EXPECT_EQ(written.out, "");
  EXPECT_NE(written.err.find(dir.at("f.png")), std::string::npos) << written.err;
  const Image image = read_image(dir.at("f.png"));
  EXPECT_EQ(image.width, kFigureWidth);
  EXPECT_EQ(image.height, kFigureHeight);
  EXPECT_EQ(image.pixels, draw_figure(solve()).pixels);
  const auto quiet =
      cglab::testing::run_cglab("homework --figure '" + dir.at("g.png") + "' --size 300x100 -q", dir.at("run"));
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(read_image(dir.at("g.png")).width, 300);
  // A folder or a missing folder is refused before drawing, and nothing is left behind.
  const auto folder = cglab::testing::run_cglab("homework --figure '" + dir.path().string() + "'", dir.at("run"));
  EXPECT_EQ(folder.status, 1);
  EXPECT_NE(folder.err.find("cglab: "), std::string::npos);
  const auto missing = cglab::testing::run_cglab("homework --figure '" + dir.at("no/f.png") + "'", dir.at("run"));
  EXPECT_EQ(missing.status, 1);
  for (const char* bad :
       {"--json --figure x.png", "--questions --json", "--size 300x100", "-q", "--figure x.png --size 10x100"})
    EXPECT_EQ(cglab::testing::run_cglab(std::string("homework ") + bad, dir.at("run")).status, 2) << bad;
}

}  // namespace
}  // namespace cglab::homework
