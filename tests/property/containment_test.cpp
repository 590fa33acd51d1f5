// SPDX-License-Identifier: Apache-2.0
// Containment and separation: every answer against direct exact tests on sampled placements (Q + t
// inside P by its boundary; overlap by the swept-robot checker), exact fits, and minimality along
// a direction.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "msum/apps.hpp"
#include "msum/boolean.hpp"
#include "msum/kernel_metrics.hpp"
#include "support/swept_collision.hpp"

namespace msum {
namespace {

RatPoint pt(const mpq_class& x, const mpq_class& y) { return RatPoint(x, y); }

RatPolygonWithHoles rect(long x0, long y0, long x1, long y1) { return {{pt(x0, y0), pt(x1, y0), pt(x1, y1), pt(x0, y1)}, {}}; }

// Q + t inside the simple polygon p: every point of Q + t's boundary is in p (p has no holes, so
// by the Jordan curve theorem the rest of Q + t is too). Each edge is cut where it meets p's
// edges; the cuts and the middles of the pieces are located in p.
bool inside(const RatRing& p, const RatRing& q, const RatPoint& t) {
  for (std::size_t i = 0; i < q.size(); ++i) {
    const RatPoint a = q[i] + t, b = q[(i + 1) % q.size()] + t;
    std::vector<RatPoint> cuts{a, b};
    for (std::size_t j = 0; j < p.size(); ++j) {
      const SegmentIntersection m = intersect_segments(a, b, p[j], p[(j + 1) % p.size()]);
      if (m.kind == SegmentMeet::Disjoint) continue;
      cuts.push_back(m.first);
      if (m.kind == SegmentMeet::Overlap) cuts.push_back(m.second);
    }
    std::sort(cuts.begin(), cuts.end(), RatPointLess{});
    for (std::size_t k = 0; k < cuts.size(); ++k) {
      if (locate(p, cuts[k]) == Location::Outside) return false;
      if (k + 1 < cuts.size() && locate(p, midpoint(cuts[k], cuts[k + 1])) == Location::Outside) return false;
    }
  }
  return true;
}

bool in_answer(const Containment& c, const RatPoint& t) {
  for (const RatPolygonWithHoles& p : c.region) {
    if (locate(p.outer, t) == Location::Outside) continue;
    bool in_hole = false;
    for (const RatRing& h : p.holes) in_hole |= locate(h, t) == Location::Inside;
    if (!in_hole) return true;
  }
  for (const auto& [a, b] : c.degenerate.segments) {
    if (on_segment(t, a, b)) return true;
  }
  return std::find(c.degenerate.points.begin(), c.degenerate.points.end(), t) != c.degenerate.points.end();
}

const std::vector<RatRing>& small_shapes() {
  static const std::vector<RatRing> shapes = {
      {pt(0, 0), pt(2, 0), pt(2, 2), pt(0, 2)},
      {pt(0, 0), pt(3, 0), pt(3, 1), pt(0, 1)},
      {pt(0, 0), pt(2, 0), pt(0, 1)},
      {pt(0, 0), pt(2, 0), pt(2, 1), pt(1, 1), pt(1, 2), pt(0, 2)},
      {pt(1, 1), pt(2, 1), pt(2, 2), pt(1, 2)},
  };
  return shapes;
}

// A random orthogonal container: the union of a few integer rectangles, one polygon without holes.
std::optional<RatPolygonWithHoles> random_container(std::mt19937_64& rng) {
  RatPolygonSet rects;
  const int n = 2 + static_cast<int>(rng() % 5);
  for (int k = 0; k < n; ++k) {
    const long x = static_cast<long>(rng() % 9), y = static_cast<long>(rng() % 9);
    rects.push_back(rect(x, y, x + 1 + static_cast<long>(rng() % 5), y + 1 + static_cast<long>(rng() % 5)));
  }
  RatPolygonSet u = boolean_operation(rects, {}, BooleanOp::Union).polygons;
  std::sort(u.begin(), u.end(), [](const auto& a, const auto& b) { return area({a}) > area({b}); });
  if (u.empty() || !u[0].holes.empty()) return std::nullopt;
  return u[0];
}

TEST(Containment, AgreesWithTheBoundaryTestOnSampledPlacements) {
  std::mt19937_64 rng(3);
  int with_fits = 0, empty = 0, tested = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const auto p = random_container(rng);
    if (!p) continue;
    const RatRing& q = small_shapes()[rng() % small_shapes().size()];
    auto c = containment({*p}, {{q, {}}});
    ASSERT_TRUE(c.ok());
    const Containment& r = c.value();
    ++tested;
    with_fits += !r.degenerate.empty();
    empty += r.empty();
    std::vector<RatPoint> samples;
    for (const RatPolygonWithHoles& poly : r.region) {
      for (std::size_t i = 0; i < poly.outer.size(); ++i) {
        samples.push_back(poly.outer[i]);
        samples.push_back(midpoint(poly.outer[i], poly.outer[(i + 1) % poly.outer.size()]));
      }
    }
    for (const auto& [a, b] : r.degenerate.segments) {
      samples.push_back(a);
      samples.push_back(b);
      samples.push_back(midpoint(a, b));
    }
    for (const RatPoint& x : r.degenerate.points) samples.push_back(x);
    for (int k = 0; k < 150; ++k) {
      mpq_class x(static_cast<long>(rng() % 60) - 10, 4), y(static_cast<long>(rng() % 60) - 10, 4);
      x.canonicalize();
      y.canonicalize();
      samples.push_back(pt(x, y));
    }
    for (const RatPoint& t : samples) {
      EXPECT_EQ(in_answer(r, t), inside(p->outer, q, t)) << "seed 3, trial " << trial << ", t = " << t.to_string();
    }
    if (const auto one = r.one()) {
      EXPECT_TRUE(inside(p->outer, q, *one)) << one->to_string();
    } else {
      EXPECT_TRUE(r.empty());
    }
  }
  EXPECT_GT(tested, 20);
  EXPECT_GT(with_fits, 3);  // exact fits (a point, a segment) are exercised
  EXPECT_GT(empty, 0);
}

TEST(Containment, ExactFitsAreAPointOrASegment) {
  const RatPolygonSet box = {rect(0, 0, 4, 4)};
  auto same = containment(box, box);
  ASSERT_TRUE(same.ok());
  EXPECT_TRUE(same.value().region.empty());
  EXPECT_EQ(same.value().degenerate.points, std::vector<RatPoint>{pt(0, 0)});
  EXPECT_TRUE(same.value().degenerate.segments.empty());
  auto bar = containment(box, {rect(0, 0, 4, 1)});
  ASSERT_TRUE(bar.ok());
  EXPECT_TRUE(bar.value().region.empty());
  ASSERT_EQ(bar.value().degenerate.segments.size(), 1u);
  EXPECT_EQ(bar.value().degenerate.segments[0], std::make_pair(pt(0, 0), pt(0, 3)));
  auto too_big = containment(box, {rect(0, 0, 5, 1)});
  ASSERT_TRUE(too_big.ok());
  EXPECT_TRUE(too_big.value().empty());
  EXPECT_FALSE(too_big.value().one().has_value());
  // A translated, rational Q: the answer moves with Q's own coordinates.
  auto shifted = containment(box, {{{pt(mpq_class(1, 2), 1), pt(mpq_class(5, 2), 1), pt(mpq_class(5, 2), 3),
                                      pt(mpq_class(1, 2), 3)}, {}}});
  ASSERT_TRUE(shifted.ok());
  ASSERT_EQ(shifted.value().region.size(), 1u);
  EXPECT_EQ(area(shifted.value().region), 4);
  EXPECT_EQ(shifted.value().one(), pt(mpq_class(-1, 2), -1));
}

TEST(Separation, TheVectorSeparatesAndNothingShorterAlongItDoes) {
  std::mt19937_64 rng(5);
  int overlapping = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const auto p = random_container(rng);
    if (!p) continue;
    RatRing q = small_shapes()[rng() % small_shapes().size()];
    const RatPoint shift(static_cast<long>(rng() % 10), static_cast<long>(rng() % 10));
    for (RatPoint& v : q) v = v + shift;
    const RatPolygonSet ps{*p}, qs{{q, {}}};
    const test::SweptCollision checker(qs, ps);  // Q moving among the obstacle P
    auto s = separation(ps, qs);
    ASSERT_TRUE(s.ok());
    const Separation& r = s.value();
    EXPECT_EQ(r.overlapping, checker.overlaps(RatPoint(0, 0))) << "seed 5, trial " << trial;
    EXPECT_FALSE(checker.overlaps(r.vector)) << "seed 5, trial " << trial << ": v = " << r.vector.to_string();
    EXPECT_EQ(r.length2, r.vector.x() * r.vector.x() + r.vector.y() * r.vector.y());
    if (!r.overlapping) {
      EXPECT_EQ(r.vector, RatPoint(0, 0));
      continue;
    }
    ++overlapping;
    // Every shorter translation on the way, and in the eight compass directions within |v|, overlaps.
    EXPECT_TRUE(checker.overlaps(RatPoint(r.vector.x() * mpq_class(999, 1000), r.vector.y() * mpq_class(999, 1000))));
    for (const RatPoint& d : {pt(1, 0), pt(1, 1), pt(0, 1), pt(-1, 1), pt(-1, 0), pt(-1, -1), pt(0, -1), pt(1, -1)}) {
      auto along = separation_along(ps, qs, d);
      ASSERT_TRUE(along.ok());
      const Separation& a = along.value();
      EXPECT_FALSE(checker.overlaps(a.vector)) << "direction " << d.to_string() << ": v = " << a.vector.to_string();
      EXPECT_TRUE(checker.overlaps(RatPoint(a.vector.x() * mpq_class(999, 1000), a.vector.y() * mpq_class(999, 1000))))
          << "direction " << d.to_string() << ": v = " << a.vector.to_string();
      EXPECT_GE(a.length2, r.length2) << "direction " << d.to_string();
      // Rational multiples of the direction are exact: t d with t rational.
      EXPECT_EQ(cross_sign(RatPoint(0, 0), a.vector, RatPoint(0, 0), d), Sign::Zero);
    }
  }
  EXPECT_GT(overlapping, 10);
}

TEST(Separation, KnownDepths) {
  const RatPolygonSet box = {rect(0, 0, 4, 4)}, inner = {rect(1, 1, 3, 3)};
  auto s = separation(box, inner);
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s.value().overlapping);
  EXPECT_EQ(s.value().length2, 9);
  EXPECT_EQ(s.value().vector, pt(-3, 0));  // of the four at distance 3, the lexicographically smallest
  auto diagonal = separation_along(box, inner, pt(1, 1));
  ASSERT_TRUE(diagonal.ok());
  EXPECT_EQ(diagonal.value().vector, pt(3, 3));
  auto apart = separation(box, {rect(4, 0, 5, 1)});  // touching is apart
  ASSERT_TRUE(apart.ok());
  EXPECT_FALSE(apart.value().overlapping);
  EXPECT_EQ(apart.value().length2, 0);
}

}  // namespace
}  // namespace msum
