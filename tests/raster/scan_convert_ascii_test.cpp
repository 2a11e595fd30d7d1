// Small triangles whose expected rasters were worked out by hand from the spec's rule (scan lines
// y0 … y2, pixels ⌈xL⌉ … ⌊xR⌋ with exact edge intersections) and are written out as pictures,
// top row first. Each case names the situation of Assignment 1 it exercises.
#include <gtest/gtest.h>

#include "exact_coverage.h"
#include "raster/scan_convert.h"

namespace cglab::raster {
namespace {

using testing::ascii;

std::string draw(int width, int height, Vertex a, Vertex b, Vertex c) {
  FrameBuffer frame(width, height);
  for (Vertex* v : {&a, &b, &c}) v->color = {200, 200, 200};
  scan_convert_triangle(frame, a, b, c);
  return ascii(frame);
}

Vertex at(int x, int y) { return {x, y, {}}; }

TEST(RasterAscii, FlatBottomSkipsTheFirstHalf) {
  // y0 = y1 = 0: edges x = y and x = 6 − y; the apex line y = 3 holds the single pixel x = 3.
  EXPECT_EQ(draw(8, 5, at(0, 0), at(6, 0), at(3, 3)),
            "........\n"
            "...#....\n"
            "..###...\n"
            ".#####..\n"
            "#######.\n");
}

TEST(RasterAscii, FlatTopDrawsItsTopEdgeAsOneLine) {
  // y1 = y2 = 4: the second half is the single line y = 4 from x1 to x2.
  EXPECT_EQ(draw(8, 5, at(0, 4), at(3, 1), at(6, 4)),
            "#######.\n"
            ".#####..\n"
            "..###...\n"
            "...#....\n"
            "........\n");
}

TEST(RasterAscii, MiddleVertexLeftOfTheLongEdge) {
  // L02: x = 1 + y (right). L01: x = 1 − y/2, L12: x = 5(y − 2)/2 (left).
  // y = 1: ⌈0.5⌉ … 2; y = 3: ⌈2.5⌉ … 4.
  EXPECT_EQ(draw(7, 5, at(1, 0), at(0, 2), at(5, 4)),
            ".....#.\n"
            "...##..\n"
            "####...\n"
            ".##....\n"
            ".#.....\n");
}

TEST(RasterAscii, MiddleVertexRightOfTheLongEdgeIsTheMirrorImage) {
  // The previous triangle mirrored by x → 6 − x: now L02 is the left edge.
  EXPECT_EQ(draw(7, 5, at(5, 0), at(6, 2), at(1, 4)),
            ".#.....\n"
            "..##...\n"
            "...####\n"
            "....##.\n"
            ".....#.\n");
}

TEST(RasterAscii, SliverLeavesLinesWithoutPixelCenters) {
  // L02: x = 7y/3 (left), L01: x = 8y/3 (right). y = 1: ⌈2.33⌉ = 3 > ⌊2.67⌋ = 2, nothing;
  // y = 2: ⌈4.67⌉ … ⌊5.33⌋ = 5; y = 3 is the flat top from 7 to 8.
  EXPECT_EQ(draw(9, 4, at(0, 0), at(8, 3), at(7, 3)),
            ".......##\n"
            ".....#...\n"
            ".........\n"
            "#........\n");
}

TEST(RasterAscii, CollinearPointsSetOnlyThePixelsOnTheSegment) {
  // x = y/3: the segment passes through pixel centers only at y = 0, 3, 6.
  EXPECT_EQ(draw(4, 8, at(0, 0), at(2, 6), at(1, 3)),
            "....\n"
            "..#.\n"
            "....\n"
            "....\n"
            ".#..\n"
            "....\n"
            "....\n"
            "#...\n");
  // x = 2y, every scan line meets a pixel center.
  EXPECT_EQ(draw(8, 4, at(6, 3), at(0, 0), at(4, 2)),
            "......#.\n"
            "....#...\n"
            "..#.....\n"
            "#.......\n");
}

TEST(RasterAscii, HorizontalCollinearDrawsOneLineFromLeastToGreatestX) {
  // y0 = y1 = y2: the middle vertex in y order (input order here) is not the middle in x.
  EXPECT_EQ(draw(8, 3, at(5, 1), at(1, 1), at(3, 1)),
            "........\n"
            ".#####..\n"
            "........\n");
}

TEST(RasterAscii, ThreeCoincidentPointsSetOnePixel) {
  EXPECT_EQ(draw(4, 3, at(2, 1), at(2, 1), at(2, 1)),
            "....\n"
            "..#.\n"
            "....\n");
}

TEST(RasterAscii, FarOutsideVerticesClipExactly) {
  // L02 runs from (1 − 10^6, −10^6) to (10^6 + 4, 10^6 + 3): x = y + 1 exactly, even after the walk
  // jumped 10^6 lines to reach y = 0. Vertex 1 is far to the upper left.
  EXPECT_EQ(draw(6, 4, at(1 - 1000000, -1000000), at(-1000000, 1000000), at(1000004, 1000003)),
            "#####.\n"
            "####..\n"
            "###...\n"
            "##....\n");
}

TEST(RasterAscii, PartlyBelowAndRightOfTheFrameBuffer) {
  // Flat bottom at y = −4; edges x = (y + 4)/2 and x = 8 − y. Lines y < 0 are never visited and
  // x ≥ 6 is clipped.
  EXPECT_EQ(draw(6, 4, at(0, -4), at(4, 4), at(12, -4)),
            "....##\n"
            "...###\n"
            "...###\n"
            "..####\n");
}

TEST(RasterAscii, EntirelyOutsideDrawsNothing) {
  EXPECT_EQ(draw(4, 3, at(-5, -5), at(-1, -9), at(-3, 2)), "....\n....\n....\n");
  EXPECT_EQ(draw(4, 3, at(0, 3), at(3, 3), at(2, 900000)), "....\n....\n....\n");
  EXPECT_EQ(draw(4, 3, at(4, 0), at(9, 2), at(4, 2)), "....\n....\n....\n");
}

}  // namespace
}  // namespace cglab::raster
