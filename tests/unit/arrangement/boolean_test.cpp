// SPDX-License-Identifier: Apache-2.0
// Boolean operations: hand cases, degenerate parts, identities and an exact point oracle.
#include <gtest/gtest.h>

#include <random>

#include "msum/boolean.hpp"
#include "support/generators.hpp"
#include "support/test_polygons.hpp"

namespace msum {
namespace {

RatPolygonWithHoles rect(Coord x0, Coord y0, Coord x1, Coord y1) {
  return {{Point{x0, y0}, Point{x1, y0}, Point{x1, y1}, Point{x0, y1}}, {}};
}

RatPolygonSet set_of(const std::vector<Ring>& rings) {
  RatPolygonSet out{to_rat(gen::to_polygon_set(rings).polygons()[0])};
  canonicalize(out);
  return out;
}

using testdata::locate_set;

bool apply(BooleanOp op, bool a, bool b) {
  switch (op) {
    case BooleanOp::Union: return a || b;
    case BooleanOp::Intersection: return a && b;
    case BooleanOp::Difference: return a && !b;
    case BooleanOp::SymmetricDifference: return a != b;
  }
  return false;
}

TEST(Boolean, NamesRoundTrip) {
  for (BooleanOp op : kAllBooleanOps) EXPECT_EQ(parse_boolean_op(to_string(op)), op);
  EXPECT_EQ(parse_boolean_op("xor"), BooleanOp::SymmetricDifference);
  EXPECT_FALSE(parse_boolean_op("minus"));
}

TEST(Boolean, OverlappingSquares) {
  const RatPolygonSet a{rect(0, 0, 2, 2)}, b{rect(1, 1, 3, 3)};
  EXPECT_EQ(area(boolean_operation(a, b, BooleanOp::Union).polygons), 7);
  EXPECT_EQ(boolean_operation(a, b, BooleanOp::Intersection).polygons, (RatPolygonSet{rect(1, 1, 2, 2)}));
  EXPECT_EQ(area(boolean_operation(a, b, BooleanOp::Difference).polygons), 3);
  const BooleanResult x = boolean_operation(a, b, BooleanOp::SymmetricDifference);
  EXPECT_EQ(area(x.polygons), 6);
  EXPECT_EQ(x.polygons.size(), 2u);  // two L shapes touching at (1, 2) and (2, 1)
  EXPECT_TRUE(x.degenerate.empty());
}

TEST(Boolean, SquaresSharingAnEdgeIntersectInThatSegment) {
  const RatPolygonSet a{rect(0, 0, 1, 1)}, b{rect(1, 0, 2, 1)};
  const BooleanResult i = boolean_operation(a, b, BooleanOp::Intersection);
  EXPECT_TRUE(i.polygons.empty());
  ASSERT_EQ(i.degenerate.segments.size(), 1u);
  EXPECT_EQ(i.degenerate.segments[0], std::make_pair(RatPoint(Point{1, 0}), RatPoint(Point{1, 1})));
  EXPECT_TRUE(i.degenerate.points.empty());
  EXPECT_EQ(boolean_operation(a, b, BooleanOp::Union).polygons, (RatPolygonSet{rect(0, 0, 2, 1)}));
  EXPECT_TRUE(boolean_operation(a, b, BooleanOp::Union).degenerate.empty());
  EXPECT_EQ(boolean_operation(a, b, BooleanOp::Difference).polygons, a);
  EXPECT_TRUE(boolean_operation(a, b, BooleanOp::Difference).degenerate.empty());
}

TEST(Boolean, SquaresTouchingAtACornerIntersectInAPoint) {
  const RatPolygonSet a{rect(0, 0, 1, 1)}, b{rect(1, 1, 2, 2)};
  const BooleanResult i = boolean_operation(a, b, BooleanOp::Intersection);
  EXPECT_TRUE(i.polygons.empty());
  EXPECT_EQ(i.degenerate.points, (std::vector<RatPoint>{Point{1, 1}}));
  const BooleanResult u = boolean_operation(a, b, BooleanOp::Union);
  EXPECT_EQ(u.polygons.size(), 2u);
}

TEST(Boolean, PartialEdgeContactAndAreaContactTogether) {
  // B overlaps A in a square and touches it along a further segment elsewhere.
  const RatPolygonSet a{rect(0, 0, 4, 2)};
  const RatPolygonSet b{rect(3, 1, 5, 3), rect(0, 2, 1, 3)};
  const BooleanResult i = boolean_operation(a, b, BooleanOp::Intersection);
  EXPECT_EQ(i.polygons, (RatPolygonSet{rect(3, 1, 4, 2)}));
  ASSERT_EQ(i.degenerate.segments.size(), 1u);
  EXPECT_EQ(i.degenerate.segments[0], std::make_pair(RatPoint(Point{0, 2}), RatPoint(Point{1, 2})));
}

TEST(Boolean, HoleAndIslandInside) {
  RatPolygonWithHoles frame = rect(0, 0, 10, 10);
  frame.holes.push_back({Point{2, 2}, Point{2, 8}, Point{8, 8}, Point{8, 2}});
  const RatPolygonSet a{frame}, island{rect(4, 4, 6, 6)};
  const BooleanResult u = boolean_operation(a, island, BooleanOp::Union);
  ASSERT_EQ(u.polygons.size(), 2u);
  EXPECT_EQ(area(u.polygons), 100 - 36 + 4);
  EXPECT_TRUE(boolean_operation(a, island, BooleanOp::Intersection).polygons.empty());
  EXPECT_TRUE(boolean_operation(a, island, BooleanOp::Intersection).degenerate.empty());
  // Filling the hole exactly gives the full square, with no seam.
  const BooleanResult filled = boolean_operation(a, RatPolygonSet{rect(2, 2, 8, 8)}, BooleanOp::Union);
  EXPECT_EQ(filled.polygons, (RatPolygonSet{rect(0, 0, 10, 10)}));
}

TEST(Boolean, OverlappingMembersOfOneOperandAreOneSet) {
  const RatPolygonSet a{rect(0, 0, 2, 2), rect(1, 0, 3, 2)};  // overlapping members
  const RatPolygonSet b{rect(10, 10, 11, 11)};
  EXPECT_EQ(boolean_operation(a, b, BooleanOp::Union).polygons, (RatPolygonSet{rect(0, 0, 3, 2), rect(10, 10, 11, 11)}));
}

TEST(Boolean, ComplementInABox) {
  const RatPolygonSet a{rect(1, 1, 2, 2)};
  const RatPolygonSet c = complement_in_box(a, Point{0, 0}, Point{3, 3});
  ASSERT_EQ(c.size(), 1u);
  ASSERT_EQ(c[0].holes.size(), 1u);
  EXPECT_EQ(area(c), 8);
}

TEST(Boolean, RigidMotions) {
  const RatPolygonSet a = set_of(gen::comb(5, 3));
  const RatPoint t(mpq_class(7, 3), mpq_class(-5, 2));
  EXPECT_EQ(area(translated(a, t)), area(a));
  EXPECT_EQ(translated(translated(a, t), RatPoint(-t.x(), -t.y())), a);
  EXPECT_EQ(negated(negated(a)), a);
  EXPECT_EQ(rotated_90(a, 2), negated(a));
  EXPECT_EQ(rotated_90(rotated_90(a, 1), -1), a);
  EXPECT_EQ(rotated_90(a, 4), a);
  EXPECT_EQ(mirrored(mirrored(a)), a);
  EXPECT_EQ(area(mirrored(a)), area(a));
  // Booleans commute with motions.
  const RatPolygonSet b = set_of(gen::star(6, 4));
  for (BooleanOp op : kAllBooleanOps) {
    EXPECT_EQ(boolean_operation(rotated_90(a, 1), rotated_90(b, 1), op).polygons,
              rotated_90(boolean_operation(a, b, op).polygons, 1));
    EXPECT_EQ(boolean_operation(translated(a, t), translated(b, t), op).polygons,
              translated(boolean_operation(a, b, op).polygons, t));
  }
}

// Identities and the point oracle on seeded pairs of every generator family.
TEST(Boolean, IdentitiesAndPointOracleOnGeneratedPairs) {
  std::uint64_t seed = 100;
  for (gen::Family family : gen::all_families()) {
    for (int size : {4, 8}) {
      const gen::Case ca = gen::make_case(family, size, seed++);
      const gen::Case cb = gen::make_case(family, size, seed++);
      const RatPolygonSet a = set_of(ca.rings);
      // Shift B so that the pair overlaps partly.
      const RatPolygonSet b = translated(set_of(cb.rings), RatPoint(Point{1500, 700}));
      const std::string what = ca.describe() + " and " + cb.describe();
      const RatPolygonSet u = boolean_operation(a, b, BooleanOp::Union).polygons;
      const RatPolygonSet i = boolean_operation(a, b, BooleanOp::Intersection).polygons;
      const RatPolygonSet d = boolean_operation(a, b, BooleanOp::Difference).polygons;
      const RatPolygonSet x = boolean_operation(a, b, BooleanOp::SymmetricDifference).polygons;
      EXPECT_EQ(u, boolean_operation(b, a, BooleanOp::Union).polygons) << what;
      EXPECT_EQ(i, boolean_operation(b, a, BooleanOp::Intersection).polygons) << what;
      EXPECT_EQ(area(u) + area(i), area(a) + area(b)) << what;
      EXPECT_EQ(area(d), area(a) - area(i)) << what;
      EXPECT_EQ(x, boolean_operation(d, boolean_operation(b, a, BooleanOp::Difference).polygons, BooleanOp::Union).polygons) << what;
      const RatPolygonSet box_complement = complement_in_box(b, Point{-20000, -20000}, Point{20000, 20000});
      EXPECT_EQ(d, boolean_operation(a, box_complement, BooleanOp::Intersection).polygons) << what;
      EXPECT_EQ(u, boolean_operation(u, a, BooleanOp::Union).polygons) << what;  // results are inputs
      // Point oracle at random points with odd denominators (off most lines).
      std::mt19937_64 rng(seed);
      const RatPolygonSet* results[] = {&u, &i, &d, &x};
      for (int k = 0; k < 40; ++k) {
        const RatPoint p(mpq_class(static_cast<long>(rng() % 16000) - 8000, 7), mpq_class(static_cast<long>(rng() % 16000) - 8000, 11));
        const Location la = locate_set(a, p), lb = locate_set(b, p);
        if (la == Location::Boundary || lb == Location::Boundary) continue;
        for (std::size_t o = 0; o < 4; ++o) {
          const Location lr = locate_set(*results[o], p);
          ASSERT_NE(lr, Location::Boundary) << what;
          EXPECT_EQ(lr == Location::Inside, apply(kAllBooleanOps[o], la == Location::Inside, lb == Location::Inside))
              << what << " op " << to_string(kAllBooleanOps[o]) << " at " << p.to_string();
        }
      }
    }
  }
}

}  // namespace
}  // namespace msum
