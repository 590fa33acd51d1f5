// SPDX-License-Identifier: Apache-2.0
// No-fit polygons of nesting instances: the point oracle (B at z overlaps A exactly inside the
// NFP and off its tight set), mirrored and cached NFPs equal to direct sums, identical output for
// any thread count, exact and rational rotations, inner-fit polygons, and reader errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "msum/io.hpp"
#include "msum/nesting.hpp"
#include "support/swept_collision.hpp"

namespace msum {
namespace {

std::string esicup(const std::string& name) { return std::string(MSUM_TEST_DATA) + "/esicup/" + name + ".json"; }

NestingInstance read(const std::string& name) {
  auto r = parse_nesting_file(esicup(name));
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
  return r.ok() ? std::move(r).value() : NestingInstance{};
}

bool in_closed(const RatPolygonSet& set, const RatPoint& z, bool* on_boundary) {
  for (const RatPolygonWithHoles& p : set) {
    const Location outer = locate(p.outer, z);
    if (outer == Location::Outside) continue;
    bool boundary = outer == Location::Boundary, in_hole = false;
    for (const RatRing& h : p.holes) {
      const Location l = locate(h, z);
      in_hole |= l == Location::Inside;
      boundary |= l == Location::Boundary;
    }
    if (in_hole) continue;
    *on_boundary = boundary;
    return true;
  }
  return false;
}

bool in_tight(const TightSet& t, const RatPoint& z) {
  for (const auto& [a, b] : t.segments) {
    if (on_segment(z, a, b)) return true;
  }
  return std::find(t.points.begin(), t.points.end(), z) != t.points.end();
}

TEST(NoFitPolygons, PointOracleOnShirts) {
  const NestingInstance in = read("shirts");
  NfpOptions options;
  options.threads = 2;
  auto set = no_fit_polygons(in, options);
  ASSERT_TRUE(set.ok());
  const NfpSet& s = set.value();
  ASSERT_EQ(s.nfps.size(), s.oriented.size() * s.oriented.size());
  std::mt19937_64 rng(17);
  for (std::size_t k = 0; k < s.nfps.size(); k += 7) {
    const NoFitPolygon& nfp = s.nfps[k];
    const RatRing& a = s.oriented[nfp.a].shape;
    RatRing b = s.oriented[nfp.b].shape;
    const RatPoint b0 = b[0];
    for (RatPoint& v : b) v = v - b0;
    const test::SweptCollision checker({{b, {}}}, {{a, {}}});
    std::vector<RatPoint> samples;
    for (const RatPolygonWithHoles& p : nfp.polygons) {
      for (std::size_t i = 0; i < p.outer.size(); ++i) samples.push_back(p.outer[i]);
    }
    for (const auto& [x, y] : nfp.tight.segments) samples.push_back(x);
    for (int j = 0; j < 60; ++j) {
      mpq_class x(static_cast<long>(rng() % 120) - 60, 3), y(static_cast<long>(rng() % 120) - 60, 3);
      x.canonicalize();
      y.canonicalize();
      samples.push_back(RatPoint(x, y));
    }
    for (const RatPoint& z : samples) {
      bool boundary = false;
      const bool inside = in_closed(nfp.polygons, z, &boundary) && !boundary && !in_tight(nfp.tight, z);
      EXPECT_EQ(inside, checker.overlaps(z)) << "pair " << k << ", z = " << z.to_string();
    }
  }
}

TEST(NoFitPolygons, MirroredAndCachedEqualDirectSums) {
  const NestingInstance in = read("albano");
  auto set = no_fit_polygons(in);
  ASSERT_TRUE(set.ok());
  const NfpSet& s = set.value();
  EXPECT_GT(s.from_cache, 0u);
  for (std::size_t k = 0; k < s.nfps.size(); k += 5) {
    const NoFitPolygon& nfp = s.nfps[k];
    RatRing b = s.oriented[nfp.b].shape;
    const RatPoint b0 = b[0];
    for (RatPoint& v : b) v = v - b0;
    SumOptions options;
    options.tight_set = true;
    auto direct = minkowski_sum(RatPolygonSet{{s.oriented[nfp.a].shape, {}}}, negated(RatPolygonSet{{b, {}}}), options);
    ASSERT_TRUE(direct.ok());
    EXPECT_EQ(nfp.polygons, direct.value().polygons) << "pair " << k;
    EXPECT_EQ(nfp.tight, direct.value().tight) << "pair " << k;
  }
}

TEST(NoFitPolygons, SameBytesForAnyThreadCount) {
  const NestingInstance in = read("trousers");
  std::string first;
  for (unsigned threads : {1u, 2u, 3u}) {
    NfpOptions options;
    options.threads = threads;
    auto set = no_fit_polygons(in, options);
    ASSERT_TRUE(set.ok());
    const std::string lines = write_nfp_lines(set.value(), in, 1e-6);
    if (first.empty()) first = lines;
    EXPECT_EQ(lines, first) << threads << " threads";
  }
}

TEST(NoFitPolygons, PerfectFitsAreTheTightSet) {
  // A U whose notch [2, 4] x [2, 4] is exactly as wide as the 2 x 2 square B: B slides into it
  // touching both walls, a zero-width passage of the NFP from (2, 2) up to the notch's mouth.
  NestingInstance in;
  in.name = "notch";
  in.items.push_back({"u", 1, {0}, {RatPoint(0, 0), RatPoint(6, 0), RatPoint(6, 4), RatPoint(4, 4), RatPoint(4, 2),
                                    RatPoint(2, 2), RatPoint(2, 4), RatPoint(0, 4)}});
  in.items.push_back({"b", 1, {0}, {RatPoint(0, 0), RatPoint(2, 0), RatPoint(2, 2), RatPoint(0, 2)}});
  in.strip_height = 4;
  auto set = no_fit_polygons(in);
  ASSERT_TRUE(set.ok());
  const NoFitPolygon& ub = set.value().nfps[1];
  EXPECT_EQ(ub.a, 0u);
  EXPECT_EQ(ub.b, 1u);
  const std::vector<std::pair<RatPoint, RatPoint>> passage{{RatPoint(2, 2), RatPoint(2, 4)}};
  EXPECT_EQ(ub.tight.segments, passage);
  // NFP(b, u) is its mirror: the passage seen from B, -(passage) + u0 + b0.
  const NoFitPolygon& bu = set.value().nfps[2];
  const std::vector<std::pair<RatPoint, RatPoint>> mirrored{{RatPoint(-2, -4), RatPoint(-2, -2)}};
  EXPECT_EQ(bu.tight.segments, mirrored);
  // Inner fits: the U (6 x 4) fits the strip's height exactly, a segment; B leaves a rectangle.
  ASSERT_EQ(set.value().ifps.size(), 2u);
  EXPECT_TRUE(set.value().ifps[0].polygons.empty());
  ASSERT_EQ(set.value().ifps[0].tight.segments.size(), 1u);
  EXPECT_EQ(set.value().ifps[0].tight.segments[0].first, RatPoint(0, 0));
  EXPECT_EQ(set.value().ifps[1].polygons.size(), 1u);
}

TEST(Rotations, QuarterTurnsAreExactOthersWithinTheTolerance) {
  for (long d : {0L, 90L, 180L, 270L, -90L, 360L, 450L}) {
    const Rotation r = rational_rotation(d, 1e-6);
    EXPECT_TRUE(r.exact) << d;
    EXPECT_EQ(r.cos, std::lround(std::cos(static_cast<double>(d) * M_PI / 180))) << d;
    EXPECT_EQ(r.sin, std::lround(std::sin(static_cast<double>(d) * M_PI / 180))) << d;
  }
  for (double tolerance : {1e-2, 1e-6, 1e-9}) {
    for (long d : {30L, 45L, 100L, 200L, -10L, 359L}) {
      const Rotation r = rational_rotation(d, tolerance);
      EXPECT_FALSE(r.exact);
      EXPECT_EQ(r.cos * r.cos + r.sin * r.sin, 1) << d;  // a rotation, exactly
      const double angle = std::atan2(r.sin.get_d(), r.cos.get_d()) * 180 / M_PI;
      double diff = std::fmod(angle - static_cast<double>(d) + 540.0, 360.0) - 180.0;
      EXPECT_LE(std::fabs(diff), tolerance * 1.0001 + 1e-12) << d << " at " << tolerance;
      EXPECT_LE(r.error_degrees, tolerance) << d;
    }
  }
}

TEST(NestingReader, PascalCaseAndErrors) {
  auto pascal = parse_nesting_text(
      R"({"Name": "p", "Items": [{"Id": 3, "Demand": 2, "AllowedOrientations": [0, 90.0],
          "Shape": {"Type": "simple_polygon", "Data": [[0, 0], [1.5, 0], [1.5, 1], [0, 1], [0, 0]]}}], "Strip": {"Height": 10}})",
      "p.json");
  ASSERT_TRUE(pascal.ok()) << pascal.error().describe();
  EXPECT_EQ(pascal.value().name, "p");
  ASSERT_EQ(pascal.value().items.size(), 1u);
  EXPECT_EQ(pascal.value().items[0].id, "3");
  EXPECT_EQ(pascal.value().items[0].demand, 2);
  EXPECT_EQ(pascal.value().items[0].shape.size(), 4u);
  EXPECT_EQ(pascal.value().items[0].shape[1].x(), mpq_class(3, 2));
  EXPECT_EQ(*pascal.value().strip_height, 10);
  auto item = [](const std::string& orientations, const std::string& data) {
    return parse_nesting_text(R"({"items": [{"id": 0, "demand": 1, "allowed_orientations": )" + orientations +
                                  R"(, "shape": {"type": "simple_polygon", "data": )" + data + "}}]}",
                              "bad.json");
  };
  const std::string square = "[[0, 0], [1, 0], [1, 1], [0, 1]]";
  auto unknown = item(R"([0, "quarter"])", square);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("unknown orientation value"), std::string::npos);
  auto bow = item("[0]", "[[0, 0], [2, 2], [2, 0], [0, 2]]");
  ASSERT_FALSE(bow.ok());
  EXPECT_EQ(bow.error().code, ErrorCode::SelfIntersection);
  EXPECT_EQ(bow.error().polygon, 0);
  auto circle = parse_nesting_text(R"({"items": [{"id": 0, "shape": {"type": "circle", "radius": 1}}]})", "c.json");
  ASSERT_FALSE(circle.ok());
  EXPECT_EQ(circle.error().code, ErrorCode::Unsupported);
  EXPECT_FALSE(parse_nesting_text(R"({"items": []})", "e.json").ok());
  EXPECT_FALSE(parse_nesting_text(R"({"items": [)", "t.json").ok());
}

}  // namespace
}  // namespace msum
