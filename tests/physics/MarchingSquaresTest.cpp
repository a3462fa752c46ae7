// Marching squares and the outline's simplification on small bitmaps drawn by hand, each
// against the outline worked out on paper: samples at cell centres, the outline through
// the midpoints between a solid and an air sample, solid on the left.

#include <gtest/gtest.h>

#include <algorithm>

#include "physics/collision/SegmentChain.h"
#include "physics/terrain/MarchingSquares.h"
#include "physics/terrain/OutlineSimplify.h"
#include "tests/support/TerrainPictures.h"

namespace tether {
namespace {

using Vec = Eigen::Vector2d;
using Loop = std::vector<Vec>;

// Twice the signed area (shoelace): positive counter-clockwise.
double signedArea(const Loop& loop) {
  double twice = 0.0;
  for (size_t k = 0; k < loop.size(); ++k) {
    const Vec& a = loop[k];
    const Vec& b = loop[(k + 1) % loop.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

// The same closed loop, starting anywhere.
::testing::AssertionResult sameLoop(const Loop& actual, const Loop& expected) {
  if (actual.size() != expected.size()) {
    return ::testing::AssertionFailure() << actual.size() << " vertices, expected " << expected.size();
  }
  for (size_t shift = 0; shift < actual.size(); ++shift) {
    bool all = true;
    for (size_t k = 0; k < actual.size() && all; ++k) all = actual[(k + shift) % actual.size()] == expected[k];
    if (all) return ::testing::AssertionSuccess();
  }
  ::testing::AssertionResult failure = ::testing::AssertionFailure();
  failure << "got";
  for (const Vec& v : actual) failure << " (" << v.x() << ", " << v.y() << ")";
  return failure;
}

TEST(MarchingSquares, OneCellIsADiamondThroughItsSidesMidpoints) {
  const auto loops = traceOutlines(testing::bitmapFromPicture({"#"}));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_TRUE(sameLoop(loops[0], {Vec(0.5, 0), Vec(1, 0.5), Vec(0.5, 1), Vec(0, 0.5)}));
  EXPECT_GT(signedArea(loops[0]), 0.0);     // counter-clockwise: solid on the left
  EXPECT_DOUBLE_EQ(signedArea(loops[0]), 0.5);
}

// A block of 3 x 2 cells: its sides on the cells' boundary, each corner cut by a
// 45-degree chamfer half a cell long each way, collinear midpoints merged.
TEST(MarchingSquares, ABlockHasStraightSidesAndChamferedCorners) {
  const auto loops = traceOutlines(testing::bitmapFromPicture({
      ".....",
      ".###.",
      ".###.",
      ".....",
  }));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_TRUE(sameLoop(loops[0], {Vec(1.5, 1), Vec(3.5, 1), Vec(4, 1.5), Vec(4, 2.5), Vec(3.5, 3), Vec(1.5, 3),
                                  Vec(1, 2.5), Vec(1, 1.5)}));
  EXPECT_DOUBLE_EQ(signedArea(loops[0]), 6.0 - 4 * 0.125);  // the block less four corners of 1/8
}

// Ground against the bitmap's edge: outside is air, so the outline closes along the edge.
TEST(MarchingSquares, GroundAtTheEdgeIsClosedAlongIt) {
  const auto loops = traceOutlines(testing::bitmapFromPicture({"##"}));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_TRUE(sameLoop(loops[0], {Vec(0.5, 0), Vec(1.5, 0), Vec(2, 0.5), Vec(1.5, 1), Vec(0.5, 1), Vec(0, 0.5)}));
}

// A ring: the outside runs counter-clockwise, the hole in it clockwise (solid on the left
// of both).
TEST(MarchingSquares, AHoleRunsClockwise) {
  const auto loops = traceOutlines(testing::bitmapFromPicture({
      "###",
      "#.#",
      "###",
  }));
  ASSERT_EQ(loops.size(), 2u);
  const Loop& outside = signedArea(loops[0]) > 0.0 ? loops[0] : loops[1];
  const Loop& hole = signedArea(loops[0]) > 0.0 ? loops[1] : loops[0];
  EXPECT_TRUE(sameLoop(outside, {Vec(0.5, 0), Vec(2.5, 0), Vec(3, 0.5), Vec(3, 2.5), Vec(2.5, 3), Vec(0.5, 3),
                                 Vec(0, 2.5), Vec(0, 0.5)}));
  EXPECT_TRUE(sameLoop(hole, {Vec(1.5, 1), Vec(1, 1.5), Vec(1.5, 2), Vec(2, 1.5)}));
  EXPECT_DOUBLE_EQ(signedArea(hole), -0.5);
}

// Two cells touching only at a corner (a saddle) are one piece of ground: a strip along
// the diagonal.
TEST(MarchingSquares, DiagonalNeighboursAreJoined) {
  const auto loops = traceOutlines(testing::bitmapFromPicture({
      ".#",
      "#.",
  }));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_TRUE(sameLoop(loops[0], {Vec(0.5, 0), Vec(2, 1.5), Vec(1.5, 2), Vec(0, 0.5)}));
}

// A staircase of cells, one up per one across, is one straight 45-degree slope, exactly:
// here solid below the line y = x + 1/2.
TEST(MarchingSquares, AStaircaseIsAStraightSlope) {
  const auto loops = traceOutlines(testing::bitmapFromPicture({
      "...#",
      "..##",
      ".###",
      "####",
  }));
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_TRUE(sameLoop(loops[0], {Vec(0.5, 0), Vec(3.5, 0), Vec(4, 0.5), Vec(4, 3.5), Vec(3.5, 4), Vec(0, 0.5)}));
}

TEST(MarchingSquares, NothingSolidHasNoOutline) {
  EXPECT_TRUE(traceOutlines(testing::bitmapFromPicture({"...", "..."})).empty());
}

TEST(SegmentChain, NormalsPointIntoTheAirAndConvexCornersAreLeftTurns) {
  const TerrainBitmap ring = testing::bitmapFromPicture({"###", "#.#", "###"});
  const auto chain = SegmentChain::fromLoops(traceOutlines(ring));
  ASSERT_EQ(chain->segmentCount(), 12);
  EXPECT_EQ(chain->loopCount, 2);
  for (int k = 0; k < chain->segmentCount(); ++k) {
    // Every solid cell centre near a segment's middle is behind it: the normal points away
    // from the ground.
    const Vec middle = 0.5 * (chain->segmentStart(k) + chain->segmentEnd(k));
    int near = 0;
    for (int j = 0; j < ring.height; ++j) {
      for (int i = 0; i < ring.width; ++i) {
        const Vec centre = ring.cellCentre(i, j);
        if (!ring.isSolid(i, j) || (centre - middle).norm() > 1.0) continue;
        ++near;
        EXPECT_LT((centre - middle).dot(chain->normals[size_t(k)]), 0.0) << "segment " << k;
      }
    }
    EXPECT_GT(near, 0);
  }
  // The octagon outside has 8 convex corners; the diamond hole's 4 are hollows.
  EXPECT_EQ(std::count(chain->convex.begin(), chain->convex.end(), 1), 8);
  EXPECT_EQ(chain->low, Vec(0, 0));
  EXPECT_EQ(chain->high, Vec(3, 3));
}

// Ramer-Douglas-Peucker: a vertex closer to the simplified outline than the tolerance
// goes, a farther one stays.
TEST(OutlineSimplify, DropsOnlyVerticesWithinTheTolerance) {
  const Loop square = {Vec(0, 0), Vec(2, 0.1), Vec(4, 0), Vec(4, 4), Vec(0, 4)};  // a bump of 0.1 on the bottom
  EXPECT_TRUE(sameLoop(simplifyLoop(square, 0.2), {Vec(0, 0), Vec(4, 0), Vec(4, 4), Vec(0, 4)}));
  EXPECT_TRUE(sameLoop(simplifyLoop(square, 0.05), square));
  EXPECT_TRUE(simplifyLoop({Vec(0, 0), Vec(1, 0.01), Vec(2, 0)}, 0.1).empty());  // collapses to a line
}

// Corners are kept as traced: a block's chamfers stay, so its sides stay straight and
// level however large the tolerance.
TEST(OutlineSimplify, KeepsCornersAsTraced) {
  const TerrainBitmap block = testing::bitmapWhere(30, 12, 1.0, Vec::Zero(), [](int i, int j) {
    return i >= 2 && i < 27 && j >= 3 && j < 9;
  });
  const auto loops = traceOutlines(block);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_TRUE(sameLoop(simplifyLoop(loops[0], 0.5), loops[0]));
  EXPECT_TRUE(sameLoop(simplifyLoop(loops[0], 3.0), loops[0]));
}

// Staircases of one up per two and per five across, whose steps stand 0.45 and 0.78 of
// a cell off the slope: a cell of tolerance (the terrain's default) straightens them to
// the slope and the bitmap's corners, and every traced vertex stays within the
// tolerance of what is left.
TEST(OutlineSimplify, StraightensStaircasesWithinACell) {
  for (const int across : {2, 5}) {
    const TerrainBitmap slope =
        testing::bitmapWhere(60, 14, 1.0, Vec::Zero(), [&](int i, int j) { return across * j < i; });
    const auto loops = traceOutlines(slope);
    ASSERT_EQ(loops.size(), 1u);
    const Loop simplified = simplifyLoop(loops[0], 1.0);
    EXPECT_LE(simplified.size(), 8u) << loops[0].size() << " vertices traced, one in " << across;
    for (const Vec& v : loops[0]) {
      double nearest = 1e9;
      for (size_t k = 0; k < simplified.size(); ++k) {
        const Vec a = simplified[k], b = simplified[(k + 1) % simplified.size()];
        const double t = std::clamp((v - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        nearest = std::min(nearest, (v - (a + t * (b - a))).norm());
      }
      EXPECT_LE(nearest, 1.0 + 1e-12);
    }
  }
}

}  // namespace
}  // namespace tether
