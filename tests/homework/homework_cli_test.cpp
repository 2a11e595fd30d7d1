// The real program, `cglab homework`: --json prints the contract object with the hand-derived
// values (homework_expected.h), text mode prints the worked answers, --help works, and an unknown
// flag is a usage error (exit 2), not a crash.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "homework/homework.h"
#include "homework/homework_report.h"
#include "homework_expected.h"
#include "support/run_command.h"

namespace cglab::homework {
namespace {

using test::check_contract_json;

std::string run(const std::string& args, int* status) {
  const auto r = cglab::testing::run_cglab(args, ::testing::TempDir() + "homework_cli");
  *status = r.status;
  return r.out;
}

TEST(homework_cli, json_output_parses_and_holds_the_answers) {
  int status = -1;
  const std::string out = run("homework --json", &status);
  ASSERT_EQ(status, 0);
  check_contract_json(out);
}

TEST(homework_cli, text_help_and_bad_flags) {
  int status = -1;
  const std::string text = run("homework", &status);
  EXPECT_EQ(status, 0);
  EXPECT_EQ(text, worked_text(solve()));
  run("homework --help", &status);
  EXPECT_EQ(status, 0);
  run("homework --nonsense", &status);
  EXPECT_EQ(status, 2);
}

}  // namespace
}  // namespace cglab::homework
