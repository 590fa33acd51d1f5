// SPDX-License-Identifier: Apache-2.0
// Property: decompose_rational (the slab decomposition on the exact rational path) gives the grid
// slab's pieces, in every direction, on every family whose rings do not touch; where rings touch
// at a point it also cuts the corners there (rational_slab.hpp), so its pieces are checked as a
// convex decomposition (convex, counter-clockwise, areas summing to the polygon's); divided by 7
// (no grid holds the result) its pieces are the grid pieces divided by 7; every other method is
// refused with OutOfRange.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "msum/decompose.hpp"
#include "property/property_support.hpp"

namespace msum::prop {
namespace {

// Pieces as a sorted list of canonical rings (collinear vertices dropped): the same subdivision
// gives the same list whichever Steiner vertices a piece carries on its sides.
// Each piece is written "x y, x y, ...; " so that a failure prints readable exact coordinates.
std::vector<std::string> canonical(std::vector<ConvexPiece> pieces) {
  std::vector<std::string> out;
  for (ConvexPiece& piece : pieces) {
    canonicalize(piece, true);
    std::string text;
    for (const RatPoint& p : piece) text += p.to_string() + ", ";
    out.push_back(text);
  }
  std::sort(out.begin(), out.end());
  return out;
}

RatPoint divided(const RatPoint& p, int d) { return {p.x() / d, p.y() / d}; }

RatPolygonSet divided(RatPolygonSet set, int d) {
  for (RatPolygonWithHoles& p : set) {
    for (RatPoint& v : p.outer) v = divided(v, d);
    for (RatRing& h : p.holes) {
      for (RatPoint& v : h) v = divided(v, d);
    }
  }
  return set;
}

void expect_convex_decomposition(const std::vector<ConvexPiece>& pieces, const RatPolygonSet& polygon) {
  RatPolygonSet as_set;
  for (const ConvexPiece& piece : pieces) {
    const std::size_t n = piece.size();
    ASSERT_GE(n, 3u);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NE(orientation(piece[(i + n - 1) % n], piece[i], piece[(i + 1) % n]), Sign::Negative) << piece[i].to_string();
    }
    as_set.push_back({piece, {}});
    EXPECT_GT(area(RatPolygonSet{as_set.back()}), 0);
  }
  EXPECT_EQ(area(as_set), area(polygon));
}

TEST(PropertyRationalDecompose, SameSlabPiecesAsTheGridInEveryDirection) {
  int checked = 0;
  for (gen::Family family : gen::all_families()) {
    for (std::uint64_t seed : {1, 2}) {
      const Operand o = operand(family, 24, seed, 4000);
      SCOPED_TRACE(gen::to_string(family) + " seed " + std::to_string(seed));
      for (const Point& d : {Point{0, 1}, Point{1, 0}, Point{1, 2}, Point{-3, 1}}) {
        SCOPED_TRACE("direction " + std::to_string(d.x) + "," + std::to_string(d.y));
        DecompositionOptions options;
        options.method = DecompositionMethod::Slab;
        options.direction = d;
        Result<Decomposition> grid = decompose(o.set, options);
        ASSERT_TRUE(grid.ok()) << grid.error().describe();
        Result<Decomposition> exact = decompose_rational(rat_set(o.set), options);
        ASSERT_TRUE(exact.ok()) << exact.error().describe();
        if (family == gen::Family::TouchingHoles) {
          expect_convex_decomposition(exact.value().pieces, rat_set(o.set));
          EXPECT_GE(exact.value().metrics.pieces, grid.value().metrics.pieces);
        } else {
          EXPECT_EQ(canonical(exact.value().pieces), canonical(grid.value().pieces));
          EXPECT_EQ(exact.value().metrics.pieces, grid.value().metrics.pieces);
        }
        EXPECT_EQ(exact.value().metrics.reflex_vertices, grid.value().metrics.reflex_vertices);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, static_cast<int>(gen::all_families().size()) * 2 * 4);
}

TEST(PropertyRationalDecompose, OffTheGridThePiecesAreTheGridPiecesScaled) {
  for (gen::Family family : {gen::Family::Comb, gen::Family::Holes, gen::Family::StarHoles}) {
    const Operand o = operand(family, 30, 3, 4000);
    SCOPED_TRACE(gen::to_string(family));
    DecompositionOptions options;
    options.method = DecompositionMethod::Slab;
    Result<Decomposition> grid = decompose(o.set, options);
    ASSERT_TRUE(grid.ok());
    Result<Decomposition> exact = decompose_rational(divided(rat_set(o.set), 7), options);
    ASSERT_TRUE(exact.ok()) << exact.error().describe();
    std::vector<ConvexPiece> expected = grid.value().pieces;
    for (ConvexPiece& piece : expected) {
      for (RatPoint& v : piece) v = divided(v, 7);
    }
    EXPECT_EQ(canonical(exact.value().pieces), canonical(expected));
  }
}

TEST(PropertyRationalDecompose, OtherMethodsAreOutOfRange) {
  const Operand o = operand(gen::Family::Comb, 12, 1);
  for (DecompositionMethod m : {DecompositionMethod::AngleBisector, DecompositionMethod::NaiveTriangulation}) {
    DecompositionOptions options;
    options.method = m;
    Result<Decomposition> r = decompose_rational(rat_set(o.set), options);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::OutOfRange);
    EXPECT_NE(r.error().message.find("--method slab"), std::string::npos) << r.error().message;
  }
}

}  // namespace
}  // namespace msum::prop
