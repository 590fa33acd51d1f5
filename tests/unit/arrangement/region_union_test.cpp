// SPDX-License-Identifier: Apache-2.0
// unite_regions: hand-made degenerate cases and random folds, against one planar map of every ring.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "msum/arrangement.hpp"
#include "support/generators.hpp"
#include "unit/kernel/kernel_test_util.hpp"

namespace msum {
namespace {

using Ring = std::vector<Point>;
using kernel_test::test_seed;

Ring rect(Coord x0, Coord y0, Coord x1, Coord y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }
Ring reversed(Ring r) {
  std::reverse(r.begin(), r.end());
  return r;
}

/// Line points and the regions built on them: every input edge lies on the line through its own
/// ends, as in the union of convex sums.
struct Regions {
  std::vector<RatPoint> points;
  std::vector<const RatPoint*> lines;

  explicit Regions(std::size_t capacity) { points.reserve(capacity); }  // addresses must stay put

  SupportedRings region(const std::vector<Ring>& rings) {
    SupportedRings out;
    for (const Ring& r : rings) {
      const auto base = static_cast<std::uint32_t>(points.size());
      const auto n = static_cast<std::uint32_t>(r.size());
      for (std::uint32_t k = 0; k < n; ++k) {
        points.push_back(r[k]);
        lines.push_back(&points.back());
      }
      for (std::uint32_t k = 0; k < n; ++k) out.vertices.push_back({points[base + k], base + k, base + (k + 1) % n});
      out.starts.push_back(static_cast<std::uint32_t>(out.vertices.size()));
      out.groups.push_back(0);
    }
    return out;
  }
};

/// The region where the winding of some rings is positive, as canonical polygons.
std::vector<RatPolygonWithHoles> covered(const std::vector<WeightedSegment>& segments) {
  const PlanarMap map(segments, PlanarMapOptions{1, true});
  std::vector<char> in(map.faces().size());
  for (std::uint32_t f = 0; f < in.size(); ++f) in[f] = map.winding(f, 0) > 0;
  return map.region_polygons(in);
}

void add_rings(std::vector<WeightedSegment>& s, const SupportedRings& rings) {
  for (std::uint32_t r = 0; r + 1 < rings.starts.size(); ++r) {
    for (std::uint32_t k = rings.starts[r]; k < rings.starts[r + 1]; ++k) {
      const std::uint32_t n = k + 1 < rings.starts[r + 1] ? k + 1 : rings.starts[r];
      s.push_back({rings.vertices[k].point, rings.vertices[n].point, 1, 0});
    }
  }
}

/// The contract of a result: closed rings of at least three vertices in one group, each edge on
/// its line and running the line's way.
void expect_well_formed(const SupportedRings& rings, const std::vector<const RatPoint*>& lines) {
  ASSERT_EQ(rings.starts.size(), rings.groups.size() + 1);
  for (std::uint32_t r = 0; r + 1 < rings.starts.size(); ++r) {
    EXPECT_GE(rings.starts[r + 1] - rings.starts[r], 3u);
    EXPECT_EQ(rings.groups[r], 0u);
    for (std::uint32_t k = rings.starts[r]; k < rings.starts[r + 1]; ++k) {
      const std::uint32_t n = k + 1 < rings.starts[r + 1] ? k + 1 : rings.starts[r];
      const SupportedVertex& v = rings.vertices[k];
      const RatPoint &l0 = *lines[v.line0], &l1 = *lines[v.line1];
      EXPECT_EQ(orientation(l0, l1, v.point), Sign::Zero);
      EXPECT_EQ(orientation(l0, l1, rings.vertices[n].point), Sign::Zero);
      EXPECT_EQ(cross_sign(l0, l1, v.point, rings.vertices[n].point), Sign::Zero);
      EXPECT_EQ(dot_sign(RatPoint(Point{0, 0}), l1 - l0, rings.vertices[n].point - v.point), Sign::Positive);
    }
  }
}

/// unite_regions(a, b) bounds exactly the union of the two regions.
void expect_union(const std::vector<Ring>& a, const std::vector<Ring>& b) {
  Regions regions(64 + 4 * (a.size() + b.size()) * 16);
  const SupportedRings ra = regions.region(a), rb = regions.region(b);
  const std::optional<SupportedRings> u = unite_regions(ra, rb, regions.lines);
  ASSERT_TRUE(u.has_value());
  expect_well_formed(*u, regions.lines);
  std::vector<WeightedSegment> both, result;
  add_rings(both, ra);
  add_rings(both, rb);
  add_rings(result, *u);
  EXPECT_EQ(covered(result), covered(both));
}

TEST(RegionUnion, OverlappingSquares) { expect_union({rect(0, 0, 4, 4)}, {rect(2, 2, 6, 6)}); }

TEST(RegionUnion, SquaresSharingAnEdgeBecomeARectangle) {
  expect_union({rect(0, 0, 4, 4)}, {rect(4, 0, 8, 4)});
  expect_union({rect(0, 0, 4, 4)}, {rect(4, 1, 8, 3)});  // part of an edge
  expect_union({rect(0, 0, 4, 4)}, {rect(4, -2, 8, 6)});  // longer than the edge
}

TEST(RegionUnion, SquaresTouchingAtACorner) { expect_union({rect(0, 0, 4, 4)}, {rect(4, 4, 8, 8)}); }

TEST(RegionUnion, EqualSquares) { expect_union({rect(0, 0, 4, 4)}, {rect(0, 0, 4, 4)}); }

TEST(RegionUnion, ContainedEitherWay) {
  expect_union({rect(0, 0, 10, 10)}, {rect(2, 2, 5, 5)});
  expect_union({rect(2, 2, 5, 5)}, {rect(0, 0, 10, 10)});
  expect_union({rect(0, 0, 10, 10)}, {rect(0, 0, 5, 5)});  // touching from inside along two edges
}

TEST(RegionUnion, EdgesOverlappingTheSameWay) {
  expect_union({rect(0, 0, 4, 4)}, {rect(2, 0, 6, 3)});  // bottom edges overlap, both eastward
  expect_union({rect(0, 0, 4, 4)}, {rect(1, 0, 3, 2)});  // inside, sharing part of the bottom edge
}

TEST(RegionUnion, TJunctions) {
  expect_union({rect(0, 0, 4, 4)}, {{{2, 4}, {3, 6}, {1, 6}}});  // a corner on the other's edge
  expect_union({rect(0, 0, 4, 4)}, {{{2, 0}, {6, 2}, {2, 4}}});  // two corners on the other's edges
}

TEST(RegionUnion, HolesFilledOpenedAndKept) {
  const std::vector<Ring> frame = {rect(0, 0, 10, 10), reversed(rect(3, 3, 7, 7))};
  expect_union(frame, {rect(3, 3, 7, 7)});    // fills the hole exactly
  expect_union(frame, {rect(4, 4, 6, 6)});    // an island in the hole
  expect_union(frame, {rect(2, 4, 8, 6)});    // crosses the hole: two holes remain
  expect_union(frame, {rect(5, 4, 12, 6)});   // from the hole out through the frame: a notch
  expect_union(frame, {rect(3, 3, 5, 5)});    // in a corner of the hole
  expect_union(frame, {rect(-2, -2, 12, 12)});  // covers everything
  expect_union({rect(4, 4, 6, 6)}, frame);
}

TEST(RegionUnion, RegionsOfSeveralRingsTouchingAtVertices) {
  const std::vector<Ring> checker = {rect(0, 0, 2, 2), rect(2, 2, 4, 4)};
  expect_union(checker, {rect(2, 0, 4, 2)});
  expect_union(checker, {rect(1, 1, 3, 3)});
  expect_union(checker, {rect(0, 2, 2, 4), rect(2, 0, 4, 2)});  // together: one square
}

TEST(RegionUnion, FarApartRegionsPassThroughUntouched) {
  expect_union({rect(0, 0, 2, 2), rect(100, 0, 102, 2)}, {rect(50, 50, 52, 52)});
}

TEST(RegionUnion, ManyLongEdgesOverlappingInX) {
  // Every horizontal edge spans most of the x range, so the scan for edges near the other part
  // exceeds its step budget and cuts every edge near the other region's box instead.
  std::vector<Ring> a, b;
  for (Coord i = 0; i < 60; ++i) {
    a.push_back(rect(0, 4 * i, 1000, 4 * i + 1));
    b.push_back(rect(500, 4 * i + 2, 1500, 4 * i + 3));
  }
  b.push_back(rect(700, -1, 710, 4 * 60));  // a bar across all of them: crossings and T-junctions
  expect_union(a, b);
}

// Random convex polygons on a small grid (shared edges, collinear runs, touching corners are
// common), united one at a time and in two folds, against one map of all of them.
Ring random_convex(std::mt19937_64& rng, Coord size) {
  std::vector<Point> pts;
  std::uniform_int_distribution<Coord> c(0, size);
  const int n = 3 + static_cast<int>(rng() % 5);
  for (int i = 0; i < n; ++i) pts.push_back({c(rng), c(rng)});
  return gen::convex_hull(std::move(pts));
}

TEST(RegionUnion, RandomFoldsMatchOneMap) {
  std::mt19937_64 rng(test_seed());
  for (int trial = 0; trial < 60; ++trial) {
    const Coord size = trial % 2 ? 6 : 40;
    std::vector<Ring> pieces;
    while (pieces.size() < 12) {
      Ring r = random_convex(rng, size);
      if (r.size() >= 3) pieces.push_back(std::move(r));
    }
    Regions regions(256);
    std::vector<SupportedRings> parts;
    for (const Ring& p : pieces) parts.push_back(regions.region({p}));
    // Two folds of six pieces each, then their union: regions with holes and pinches meet.
    auto fold = [&](std::size_t lo, std::size_t hi) {
      SupportedRings acc = parts[lo];
      for (std::size_t i = lo + 1; i < hi; ++i) {
        std::optional<SupportedRings> u = unite_regions(acc, parts[i], regions.lines);
        EXPECT_TRUE(u.has_value());
        acc = std::move(*u);
      }
      return acc;
    };
    const SupportedRings left = fold(0, 6), right = fold(6, 12);
    const std::optional<SupportedRings> all = unite_regions(left, right, regions.lines);
    ASSERT_TRUE(all.has_value());
    expect_well_formed(*all, regions.lines);
    std::vector<WeightedSegment> every, result;
    for (const SupportedRings& p : parts) add_rings(every, p);
    add_rings(result, *all);
    EXPECT_EQ(covered(result), covered(every)) << "trial " << trial;
  }
}

TEST(RegionUnion, CutsOnlyEdgesNearTheOther) {
  Regions regions(64);
  const SupportedRings a = regions.region({rect(0, 0, 4, 4), rect(100, 0, 104, 4)});
  const SupportedRings b = regions.region({rect(2, 2, 6, 6)});
  CutSize cut;
  ASSERT_TRUE(unite_regions(a, b, regions.lines, &cut).has_value());
  // Cut: only edges whose boxes meet the box of an edge of the other: the near square's right
  // and top edges, b's bottom and left edges (6 points), crossing twice, each crossing splitting
  // two edges. The far square, and b's right edge (x = 6, meeting no box of a), are not cut.
  EXPECT_EQ(cut.vertices, 8u);
  EXPECT_EQ(cut.edges, 8u);
}

}  // namespace
}  // namespace msum
