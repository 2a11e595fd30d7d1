// "About this assignment" embedding: each fixture lab's about.md comes back
// from lab_about() byte for byte, compared with the file read here; a lab without one has none.
#include <gtest/gtest.h>

#include <string>

#include "app/lab_about.h"
#include "support/run_command.h"

namespace cglab {
namespace {

TEST(LabAbout, EveryAboutFileIsEmbeddedByteForByte) {
  for (const char* lab : {"alpha", "beta"}) {
    SCOPED_TRACE(lab);
    const std::string file = cglab::testing::read_whole_file(std::string(CGLAB_FIXTURE_LABS) + "/" + lab + "/about.md");
    ASSERT_FALSE(file.empty());
    EXPECT_EQ(std::string(lab_about(lab)), file);
  }
  EXPECT_GT(lab_about("beta").size(), 8000u) << "the fixture should span literal pieces";
}

TEST(LabAbout, ALabWithoutOneHasNone) {
  EXPECT_TRUE(lab_about("gamma").empty());
  EXPECT_TRUE(lab_about("").empty());
  EXPECT_TRUE(lab_about("nonexistent").empty());
}

}  // namespace
}  // namespace cglab
