// `cglab curve sample` through the real binary (docs/reference.md, "Curves"): CSV shape, forward vs
// direct at K = 1000 within 1e-7 relative, the midpoints at t = 0, and FILE:LINE refusals.
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/text_input.h"
#include "support/run_command.h"

namespace cglab {
namespace {

using testing::run_cglab;

std::vector<std::vector<double>> parse_csv(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (auto token : split_tokens(line, ',')) row.push_back(*parse_double(token));
    rows.push_back(row);
  }
  return rows;
}

TEST(CurvesCommand, SamplesEverySegmentForwardWithin1e7OfDirect) {
  const std::string file = ::testing::TempDir() + "curves_cli_" + std::to_string(::getpid()) + ".curve";
  testing::write_whole_file(file, "# x y\n0 0\n4 0\n4 4\n0 4\n");
  std::string header_f, header_d;
  const auto f = run_cglab("curve sample '" + file + "' --steps 1000", file);
  const auto d = run_cglab("curve sample '" + file + "' --steps 1000 --method direct", file);
  ASSERT_EQ(f.status, 0) << f.err;
  ASSERT_EQ(d.status, 0) << d.err;
  const auto rf = parse_csv(f.out, &header_f), rd = parse_csv(d.out, &header_d);
  EXPECT_EQ(header_f, "segment,t,v0,v1");
  EXPECT_EQ(header_d, header_f);
  ASSERT_EQ(rf.size(), 4u * 1001u);
  ASSERT_EQ(rd.size(), rf.size());
  for (std::size_t i = 0; i < rf.size(); ++i) {
    EXPECT_EQ(rf[i][0], static_cast<double>(i / 1001));
    EXPECT_EQ(rf[i][1], static_cast<double>(i % 1001) / 1000);
    for (std::size_t k = 2; k < 4; ++k)
      EXPECT_LE(std::abs(rf[i][k] - rd[i][k]), 1e-7 * std::max(1.0, std::abs(rd[i][k])));
  }
  // t = 0 of segment 1 is m_1 = ((4,0) + (4,4)) / 2.
  EXPECT_EQ(rd[1001][2], 4.0);
  EXPECT_EQ(rd[1001][3], 2.0);
}

TEST(CurvesCommand, RefusesBadFilesAndUsage) {
  const std::string file = ::testing::TempDir() + "curves_cli_bad_" + std::to_string(::getpid()) + ".curve";
  testing::write_whole_file(file, "0 0\n\n4 0 1\n4 4\n");
  const auto r = run_cglab("curve sample '" + file + "' --steps 10", file);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find(file + ":3: "), std::string::npos) << r.err;
  EXPECT_NE(run_cglab("curve sample '" + file + "'", file).status, 0);
  EXPECT_NE(run_cglab("curve sample '" + file + "' --steps 0", file).status, 0);
  EXPECT_NE(run_cglab("curve sample '" + file + "' --steps 5 --method other", file).status, 0);
  EXPECT_NE(run_cglab("curve sample /nonexistent/x.curve --steps 5", file).status, 0);
}

}  // namespace
}  // namespace cglab
