// core/suggest: edit distances against hand-counted values, and when a suggestion is offered.
#include "core/suggest.h"

#include <gtest/gtest.h>

#include <vector>

namespace cglab {
namespace {

TEST(Suggest, EditDistanceCountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", "abcd"), 4u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k→s, e→i, +g
  EXPECT_EQ(edit_distance("shto", "shot"), 1u);       // one transposition
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
  EXPECT_EQ(edit_distance("raster", "raster"), 0u);
  EXPECT_EQ(edit_distance("abc", "ca"), 3u);  // optimal string alignment: no edit of a swapped pair
}

TEST(Suggest, OffersOnlyCloseNames) {
  const std::vector<std::string> labs = {"raster", "rotations", "flight", "raytrace", "particles"};
  EXPECT_EQ(closest_name("rastr", labs), "raster");
  EXPECT_EQ(closest_name("partciles", labs), "particles");
  EXPECT_EQ(closest_name("flihgt", labs), "flight");
  EXPECT_FALSE(closest_name("homework", labs));  // nothing close: no guess
  EXPECT_FALSE(closest_name("xy", labs));
  EXPECT_EQ(did_you_mean("raytrcae", labs), " (did you mean 'raytrace'?)");
  EXPECT_EQ(did_you_mean("zzz", labs), "");
}

}  // namespace
}  // namespace cglab
