// SPDX-License-Identifier: Apache-2.0
// Unit tests of on_segment, in_segment_interior, segments_intersect, intersect_segments, line_intersection.
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "msum/error.hpp"
#include "msum/kernel.hpp"
#include "unit/kernel/kernel_test_util.hpp"

namespace msum {

[[maybe_unused]] static void PrintTo(Sign v, std::ostream* os) { *os << "Sign(" << static_cast<int>(v) << ")"; }
[[maybe_unused]] static void PrintTo(SegmentMeet m, std::ostream* os) {
  *os << (m == SegmentMeet::Disjoint ? "Disjoint" : m == SegmentMeet::Point ? "Point" : "Overlap");
}
[[maybe_unused]] static void PrintTo(const RatPoint& p, std::ostream* os) { *os << "(" << p.to_string() << ")"; }

namespace {

using kernel_test::pow2;
using kernel_test::test_seed;

mpq_class frac(long n, long d) {
  mpq_class r(n, d);
  r.canonicalize();
  return r;
}
RatPoint P(Coord x, Coord y) { return RatPoint(Point{x, y}); }
RatPoint Q(const mpq_class& x, const mpq_class& y) { return RatPoint(x, y); }

std::string str(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d) {
  return "[" + a.to_string() + " ; " + b.to_string() + "] x [" + c.to_string() + " ; " + d.to_string() + "]";
}

// ---- Independent reference (parametric, in mpq) ---------------------------------------------

mpq_class cr(const mpq_class& ux, const mpq_class& uy, const mpq_class& vx, const mpq_class& vy) {
  return ux * vy - uy * vx;
}
bool lex_less(const RatPoint& p, const RatPoint& q) { return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y()); }

SegmentIntersection reference(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d) {
  SegmentIntersection r;
  mpq_class rx = b.x() - a.x(), ry = b.y() - a.y(), sx = d.x() - c.x(), sy = d.y() - c.y();
  mpq_class qx = c.x() - a.x(), qy = c.y() - a.y();
  mpq_class den = cr(rx, ry, sx, sy);
  if (den != 0) {
    mpq_class t = cr(qx, qy, sx, sy) / den, u = cr(qx, qy, rx, ry) / den;
    if (t < 0 || t > 1 || u < 0 || u > 1) return r;
    r.kind = SegmentMeet::Point;
    r.first = RatPoint(a.x() + t * rx, a.y() + t * ry);
    return r;
  }
  if (cr(rx, ry, qx, qy) != 0) return r;  // parallel, not collinear
  RatPoint lo1 = lex_less(a, b) ? a : b, hi1 = lex_less(a, b) ? b : a;
  RatPoint lo2 = lex_less(c, d) ? c : d, hi2 = lex_less(c, d) ? d : c;
  RatPoint lo = lex_less(lo1, lo2) ? lo2 : lo1, hi = lex_less(hi1, hi2) ? hi1 : hi2;
  if (lex_less(hi, lo)) return r;
  r.first = lo;
  if (lo == hi) {
    r.kind = SegmentMeet::Point;
  } else {
    r.kind = SegmentMeet::Overlap;
    r.second = hi;
  }
  return r;
}

bool same_result(const SegmentIntersection& x, const SegmentIntersection& y) {
  if (x.kind != y.kind) return false;
  if (x.kind == SegmentMeet::Disjoint) return true;
  if (!(x.first == y.first)) return false;
  return x.kind != SegmentMeet::Overlap || x.second == y.second;
}

std::string describe(const SegmentIntersection& r) {
  std::string k = r.kind == SegmentMeet::Disjoint ? "Disjoint" : r.kind == SegmentMeet::Point ? "Point" : "Overlap";
  if (r.kind == SegmentMeet::Disjoint) return k;
  if (r.kind == SegmentMeet::Point) return k + " (" + r.first.to_string() + ")";
  return k + " (" + r.first.to_string() + ") - (" + r.second.to_string() + ")";
}

// intersect_segments must give the same answer in all 8 argument orders (swap the segments,
// reverse either), and segments_intersect must agree with it.
void expect_all_orders(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d,
                       const SegmentIntersection& expected) {
  const RatPoint* s1[2][2] = {{&a, &b}, {&b, &a}};
  const RatPoint* s2[2][2] = {{&c, &d}, {&d, &c}};
  for (int swap = 0; swap < 2; ++swap)
    for (int r1 = 0; r1 < 2; ++r1)
      for (int r2 = 0; r2 < 2; ++r2) {
        const RatPoint& p = *s1[r1][0];
        const RatPoint& q = *s1[r1][1];
        const RatPoint& u = *s2[r2][0];
        const RatPoint& v = *s2[r2][1];
        SegmentIntersection got = swap ? intersect_segments(u, v, p, q) : intersect_segments(p, q, u, v);
        bool meets = swap ? segments_intersect(u, v, p, q) : segments_intersect(p, q, u, v);
        std::string where = (swap ? str(u, v, p, q) : str(p, q, u, v));
        EXPECT_TRUE(same_result(got, expected)) << where << "\n  got      " << describe(got) << "\n  expected "
                                                << describe(expected);
        EXPECT_EQ(meets, expected.kind != SegmentMeet::Disjoint) << where;
      }
}

SegmentIntersection none() { return {}; }
SegmentIntersection at(const RatPoint& p) {
  SegmentIntersection r;
  r.kind = SegmentMeet::Point;
  r.first = p;
  return r;
}
SegmentIntersection overlap(const RatPoint& lo, const RatPoint& hi) {
  SegmentIntersection r;
  r.kind = SegmentMeet::Overlap;
  r.first = lo;
  r.second = hi;
  return r;
}

// ---- on_segment / in_segment_interior --------------------------------------------------------

void expect_on(const RatPoint& p, const RatPoint& a, const RatPoint& b, bool on, bool interior) {
  EXPECT_EQ(on_segment(p, a, b), on) << p.to_string() << " on [" << a.to_string() << " ; " << b.to_string() << "]";
  EXPECT_EQ(on_segment(p, b, a), on) << p.to_string() << " on reversed";
  EXPECT_EQ(in_segment_interior(p, a, b), interior) << p.to_string() << " interior";
  EXPECT_EQ(in_segment_interior(p, b, a), interior) << p.to_string() << " interior reversed";
}

TEST(SegmentPredicates, EndpointsAreOnButNotInterior) {
  RatPoint a = P(1, 2), b = P(7, 5);
  expect_on(a, a, b, true, false);
  expect_on(b, a, b, true, false);
}

TEST(SegmentPredicates, InteriorPoints) {
  RatPoint a = P(1, 2), b = P(7, 5);
  expect_on(P(3, 3), a, b, true, true);
  expect_on(Q(frac(4, 1), frac(7, 2)), a, b, true, true);  // midpoint
  expect_on(Q(1 + pow2(-80) * 2, 2 + pow2(-80)), a, b, true, true);  // a hair from a
  expect_on(Q(7 - pow2(-80) * 2, 5 - pow2(-80)), a, b, true, true);  // a hair from b
}

TEST(SegmentPredicates, CollinearOutsideOnEitherSide) {
  RatPoint a = P(1, 2), b = P(7, 5);
  expect_on(P(-1, 1), a, b, false, false);
  expect_on(P(9, 6), a, b, false, false);
  expect_on(Q(1 - pow2(-80) * 2, 2 - pow2(-80)), a, b, false, false);
  expect_on(Q(7 + pow2(-80) * 2, 5 + pow2(-80)), a, b, false, false);
}

TEST(SegmentPredicates, OffLinePoints) {
  RatPoint a = P(1, 2), b = P(7, 5);
  expect_on(P(3, 4), a, b, false, false);
  expect_on(Q(frac(4, 1), frac(7, 2) + pow2(-90)), a, b, false, false);
  expect_on(Q(frac(4, 1), frac(7, 2) - pow2(-90)), a, b, false, false);
}

TEST(SegmentPredicates, VerticalSegment) {
  RatPoint a = P(3, -4), b = P(3, 10);
  expect_on(P(3, 0), a, b, true, true);
  expect_on(P(3, -4), a, b, true, false);
  expect_on(P(3, 10), a, b, true, false);
  expect_on(P(3, 11), a, b, false, false);
  expect_on(P(3, -5), a, b, false, false);
  expect_on(Q(3 + pow2(-100), frac(0, 1)), a, b, false, false);
  expect_on(Q(frac(3, 1), frac(-4, 1) + pow2(-100)), a, b, true, true);
}

TEST(SegmentPredicates, HorizontalSegment) {
  RatPoint a = P(-5, 2), b = P(8, 2);
  expect_on(P(0, 2), a, b, true, true);
  expect_on(P(-5, 2), a, b, true, false);
  expect_on(P(8, 2), a, b, true, false);
  expect_on(P(9, 2), a, b, false, false);
  expect_on(P(-6, 2), a, b, false, false);
  expect_on(Q(frac(0, 1), 2 - pow2(-100)), a, b, false, false);
  expect_on(Q(8 - pow2(-100), frac(2, 1)), a, b, true, true);
}

TEST(SegmentPredicates, LongSegmentAtRangeEdge) {
  const Coord L = 2 * kMaxAbsCoord;
  RatPoint a = P(-L, -L + 1), b = P(L, L);
  // The exact point at parameter t = 1/3 is rational; one unit of its denominator off is not on.
  mpq_class t(1, 3);
  RatPoint p = Q(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
  expect_on(p, a, b, true, true);
  expect_on(Q(p.x(), p.y() + pow2(-70)), a, b, false, false);
  expect_on(P(L - 1, L - 1), a, b, false, false);
  expect_on(Q(b.x() + (b.x() - a.x()) * pow2(-100), b.y() + (b.y() - a.y()) * pow2(-100)), a, b, false, false);
}

// ---- intersect_segments: named configurations ---------------------------------------------------

TEST(SegmentIntersection, ProperCrossingAtIntegerPoint) {
  expect_all_orders(P(0, 0), P(4, 4), P(0, 4), P(4, 0), at(P(2, 2)));
}

TEST(SegmentIntersection, ProperCrossingAtExactRationalPoint) {
  // y = x / 3 meets x + y = 1 at (3/4, 1/4).
  expect_all_orders(P(0, 0), P(3, 1), P(0, 1), P(1, 0), at(Q(frac(3, 4), frac(1, 4))));
  SegmentIntersection r = intersect_segments(P(0, 0), P(3, 1), P(0, 1), P(1, 0));
  EXPECT_EQ(r.first.to_string(), "3/4 1/4");
  EXPECT_FALSE(r.first.is_small());
  // A crossing with a large prime denominator.
  expect_all_orders(P(0, 0), P(1000003, 1), P(0, 1), P(1, 0), at(Q(frac(1000003, 1000004), frac(1, 1000004))));
}

TEST(SegmentIntersection, TJunctionEndpointInInterior) {
  expect_all_orders(P(0, 0), P(4, 0), P(2, 0), P(2, 3), at(P(2, 0)));
  expect_all_orders(P(0, 0), P(4, 2), P(2, 1), P(-5, 9), at(P(2, 1)));
  // The touching endpoint is rational and the other segment long.
  RatPoint m = Q(frac(3, 2), frac(1, 2));
  expect_all_orders(P(0, 0), P(3, 1), m, P(0, 5), at(m));
}

TEST(SegmentIntersection, TJunctionNearMissIsDisjoint) {
  // The endpoint stops a hair short of the other segment.
  RatPoint m = Q(frac(3, 2), frac(1, 2) + pow2(-90));
  expect_all_orders(P(0, 0), P(3, 1), m, P(0, 5), none());
}

TEST(SegmentIntersection, SharedEndpoint) {
  expect_all_orders(P(0, 0), P(2, 1), P(2, 1), P(3, -5), at(P(2, 1)));
  expect_all_orders(P(0, 0), P(2, 1), P(5, 7), P(0, 0), at(P(0, 0)));
}

TEST(SegmentIntersection, CollinearDisjoint) {
  expect_all_orders(P(0, 0), P(1, 1), P(2, 2), P(3, 3), none());
  expect_all_orders(P(0, 0), P(2, 1), P(6, 3), P(4, 2) + Q(pow2(-80) * 2, pow2(-80)), none());
}

TEST(SegmentIntersection, CollinearTouchingAtOneEndpointIsAPoint) {
  expect_all_orders(P(0, 0), P(2, 2), P(2, 2), P(5, 5), at(P(2, 2)));
  expect_all_orders(P(-3, 1), P(0, 1), P(4, 1), P(0, 1), at(P(0, 1)));
}

TEST(SegmentIntersection, CollinearOverlapEndsAreLexicographicallySorted) {
  expect_all_orders(P(0, 0), P(4, 2), P(2, 1), P(6, 3), overlap(P(2, 1), P(4, 2)));
  // Negative slope: the lexicographically smaller end has the larger y.
  expect_all_orders(P(0, 4), P(4, 0), P(1, 3), P(6, -2), overlap(P(1, 3), P(4, 0)));
}

TEST(SegmentIntersection, CollinearOverlapReversedOrder) {
  SegmentIntersection r = intersect_segments(P(6, 3), P(2, 1), P(4, 2), P(0, 0));
  ASSERT_EQ(r.kind, SegmentMeet::Overlap);
  EXPECT_EQ(r.first, P(2, 1));
  EXPECT_EQ(r.second, P(4, 2));
}

TEST(SegmentIntersection, OneContainsTheOther) {
  expect_all_orders(P(0, 0), P(10, 0), P(3, 0), P(5, 0), overlap(P(3, 0), P(5, 0)));
  expect_all_orders(P(0, 0), P(10, 5), P(2, 1), P(10, 5), overlap(P(2, 1), P(10, 5)));  // sharing one end
}

TEST(SegmentIntersection, IdenticalSegments) {
  expect_all_orders(P(1, 2), P(5, 7), P(1, 2), P(5, 7), overlap(P(1, 2), P(5, 7)));
  RatPoint a = Q(frac(1, 3), frac(2, 7)), b = Q(frac(22, 7), frac(-1, 9));
  expect_all_orders(a, b, a, b, overlap(a, b));
}

TEST(SegmentIntersection, ParallelNonCollinear) {
  expect_all_orders(P(0, 0), P(4, 2), P(0, 1), P(4, 3), none());
  expect_all_orders(P(0, 0), P(0, 4), P(1, 0), P(1, 4), none());
  // Parallel at distance 2^-100 with overlapping projections.
  expect_all_orders(P(0, 0), P(4, 2), Q(frac(1, 1), frac(0, 1) + pow2(-100)), Q(frac(3, 1), 1 + pow2(-100)), none());
}

TEST(SegmentIntersection, NonParallelButLinesCrossOutside) {
  expect_all_orders(P(0, 0), P(1, 1), P(3, 0), P(4, -2), none());
  expect_all_orders(P(0, 0), P(1, 0), P(2, -1), P(2, 1), none());  // lines cross on the extension
}

TEST(SegmentIntersection, VerticalSegments) {
  expect_all_orders(P(3, -1), P(3, 5), P(0, 2), P(6, 2), at(P(3, 2)));
  expect_all_orders(P(3, -1), P(3, 5), P(3, 2), P(3, 9), overlap(P(3, 2), P(3, 5)));
  expect_all_orders(P(3, -1), P(3, 5), P(3, 5), P(3, 9), at(P(3, 5)));
  expect_all_orders(P(3, -1), P(3, 5), P(3, 6), P(3, 9), none());
  expect_all_orders(P(3, -1), P(3, 5), P(4, -1), P(4, 5), none());
  expect_all_orders(P(3, -1), P(3, 5), P(0, 0), P(6, 3), at(Q(frac(3, 1), frac(3, 2))));
}

TEST(SegmentIntersection, ThreeSegmentsThroughOnePoint) {
  // s1, s2 cross at a rational point p; s3 has integer ends L1 and L1 + 2 den (p - L1), so it
  // passes through p at parameter 1 / (2 den).
  RatPoint a = P(0, 0), b = P(7, 3), c = P(0, 5), d = P(6, -1);
  SegmentIntersection r12 = intersect_segments(a, b, c, d);
  ASSERT_EQ(r12.kind, SegmentMeet::Point);
  RatPoint p = r12.first;
  EXPECT_EQ(p, reference(a, b, c, d).first);
  ASSERT_FALSE(p.is_integer());
  mpz_class den = lcm(p.x().get_den(), p.y().get_den());
  RatPoint l1 = P(-3, 9);  // on neither line
  mpq_class ex = (p.x() - l1.x()) * den * 2, ey = (p.y() - l1.y()) * den * 2;
  ASSERT_EQ(ex.get_den(), 1);
  RatPoint l2 = Q(l1.x() + ex, l1.y() + ey);
  SegmentIntersection r13 = intersect_segments(a, b, l1, l2), r23 = intersect_segments(c, d, l2, l1);
  ASSERT_EQ(r13.kind, SegmentMeet::Point);
  ASSERT_EQ(r23.kind, SegmentMeet::Point);
  EXPECT_EQ(r13.first, p);
  EXPECT_EQ(r23.first, p);
  EXPECT_EQ(r13.first.to_string(), p.to_string());
  EXPECT_EQ(compare_xy(r13.first, r23.first), Sign::Zero);
  expect_all_orders(a, b, l1, l2, at(p));
  expect_all_orders(c, d, l1, l2, at(p));
}

TEST(SegmentIntersection, ThreeSegmentsThroughOnePointRandom) {
  std::uint64_t seed = test_seed() + 20;
  std::cout << "[ seed     ] SegmentIntersection.ThreeSegmentsThroughOnePointRandom seed=" << seed << "\n";
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  const Coord K = kMaxAbsCoord;
  std::uniform_int_distribution<Coord> coord(-K, K), small(-1000, 1000);
  int done = 0;
  for (int i = 0; i < 300; ++i) {
    RatPoint a = P(coord(rng), coord(rng)), b = P(coord(rng), coord(rng));
    RatPoint c = P(coord(rng), coord(rng)), d = P(coord(rng), coord(rng));
    SegmentIntersection r12 = reference(a, b, c, d);
    if (r12.kind != SegmentMeet::Point) continue;
    RatPoint p = r12.first;
    // Third segment through p: from a lattice point near p, direction from p, scaled to integers.
    mpz_class fx = p.x().get_num() / p.x().get_den(), fy = p.y().get_num() / p.y().get_den();
    RatPoint l1 = P(fx.get_si() + small(rng), fy.get_si() + small(rng));
    if (l1 == p) continue;
    mpz_class den = lcm(p.x().get_den(), p.y().get_den());
    RatPoint l2 = Q(l1.x() + (p.x() - l1.x()) * den * 2, l1.y() + (p.y() - l1.y()) * den * 2);
    SegmentIntersection r12k = intersect_segments(a, b, c, d);
    SegmentIntersection r13 = intersect_segments(a, b, l1, l2), r23 = intersect_segments(d, c, l2, l1);
    ASSERT_EQ(r12k.kind, SegmentMeet::Point) << str(a, b, c, d);
    ASSERT_EQ(r13.kind, SegmentMeet::Point) << str(a, b, l1, l2);
    ASSERT_EQ(r23.kind, SegmentMeet::Point) << str(d, c, l2, l1);
    ASSERT_EQ(r12k.first, p);
    ASSERT_EQ(r13.first, p);
    ASSERT_EQ(r23.first, p);
    EXPECT_EQ(orientation(a, b, p), Sign::Zero);
    EXPECT_EQ(orientation(c, d, p), Sign::Zero);
    EXPECT_EQ(orientation(l1, l2, p), Sign::Zero);
    ++done;
  }
  EXPECT_GT(done, 30);
}

TEST(SegmentIntersection, RationalEndpoints) {
  // Direction (3, 3) and (3, -3) from rational starts: cross at (2, 11/6).
  RatPoint a = Q(frac(1, 2), frac(1, 3)), b = Q(frac(7, 2), frac(10, 3));
  RatPoint c = Q(frac(1, 2), frac(10, 3)), d = Q(frac(7, 2), frac(1, 3));
  expect_all_orders(a, b, c, d, at(Q(frac(2, 1), frac(11, 6))));
  // Collinear overlap with rational ends on the same line.
  RatPoint e = Q(frac(3, 2), frac(4, 3)), f = Q(frac(9, 2), frac(13, 3));
  expect_all_orders(a, b, e, f, overlap(e, b));
  // Touch at a rational endpoint.
  expect_all_orders(a, b, b, Q(frac(1, 7), frac(1, 11)), at(b));
}

TEST(SegmentIntersection, CoordinatesNearTwoToThe32) {
  const Coord L = 2 * kMaxAbsCoord;  // 2^32 - 2, the largest sum of two input coordinates
  expect_all_orders(P(-L, -L), P(L, L), P(-L, L), P(L, -L), at(P(0, 0)));
  expect_all_orders(P(-L, -L), P(L, L), P(L, L), P(L, -L), at(P(L, L)));
  expect_all_orders(P(-L, -L), P(L, L), P(-L + 2, -L + 2), P(L - 2, L - 2), overlap(P(-L + 2, -L + 2), P(L - 2, L - 2)));
  expect_all_orders(P(-L, -L), P(L, L), P(-L, -L + 1), P(L, L + 1 - 2), reference(P(-L, -L), P(L, L), P(-L, -L + 1), P(L, L - 1)));
  // Nearly parallel long segments that do cross.
  RatPoint a = P(-L, -L), b = P(L, L - 1), c = P(-L, -L + 1), d = P(L, L - 3);
  SegmentIntersection e = reference(a, b, c, d);
  ASSERT_EQ(e.kind, SegmentMeet::Point);
  expect_all_orders(a, b, c, d, e);
  EXPECT_EQ(orientation(a, b, e.first), Sign::Zero);
  EXPECT_EQ(orientation(c, d, e.first), Sign::Zero);
  // Nearly parallel long segments that just miss.
  expect_all_orders(P(-L, -L), P(L, L - 1), P(-L, -L + 1), P(L, L), none());
}

TEST(SegmentIntersection, BigIntegerAndRationalCoordinatesBeyondFastPath) {
  // The same configurations shifted by 2^60 (no longer small) and scaled by 2^-70.
  mpq_class off = pow2(60) + 1, sc = pow2(-70) * 3;
  auto B = [&](Coord x, Coord y) { return Q(off + x, off - y); };
  auto R = [&](Coord x, Coord y) { return Q(sc * x + frac(1, 3), sc * y - frac(1, 7)); };
  expect_all_orders(B(0, 0), B(4, 4), B(0, 4), B(4, 0), at(B(2, 2)));
  expect_all_orders(B(0, 0), B(4, 2), B(2, 1), B(6, 3), overlap(B(2, 1), B(4, 2)));
  expect_all_orders(R(0, 0), R(4, 2), R(2, 1), R(6, 3), overlap(R(2, 1), R(4, 2)));
  expect_all_orders(R(0, 0), R(2, 2), R(2, 2), R(5, 5), at(R(2, 2)));
  expect_all_orders(R(0, 0), R(4, 0), R(2, 0), R(2, 3), at(R(2, 0)));
  expect_all_orders(R(0, 0), R(3, 1), R(0, 1), R(1, 0),
                    at(Q(sc * frac(3, 4) + frac(1, 3), sc * frac(1, 4) - frac(1, 7))));
}

// ---- Random differential test on a tiny grid (every degeneracy), under several maps -----------

TEST(SegmentIntersection, RandomTinyGridAllDegeneraciesAgainstReference) {
  std::uint64_t seed = test_seed() + 21;
  std::cout << "[ seed     ] SegmentIntersection.RandomTinyGridAllDegeneraciesAgainstReference seed=" << seed << "\n";
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<Coord> g(-3, 3);
  const Coord L = 2 * kMaxAbsCoord;
  // Maps from the tiny grid to: small integers, the edge of the range, big integers, rationals
  // with huge denominators, and a shear (which changes the lexicographic order).
  std::vector<std::function<RatPoint(Coord, Coord)>> maps = {
      [](Coord x, Coord y) { return P(x, y); },
      [&](Coord x, Coord y) { return P(x * (L / 3), -y * (L / 3)); },
      [&](Coord x, Coord y) { return P(x + (L - 3), y - (L - 3)); },
      [](Coord x, Coord y) { return Q(pow2(62) * x + pow2(62) + 1, pow2(62) * y - 5); },
      [](Coord x, Coord y) {
        mpq_class s(mpz_class(1), (mpz_class(1) << 61) - 1);
        return Q(s * x + frac(1, 3), s * y - frac(2, 9));
      },
      [](Coord x, Coord y) { return P(x + 2 * y, y); },
      [](Coord x, Coord y) { return Q(mpq_class(x) / 7 - mpq_class(y) / 11, mpq_class(y) / 13 + pow2(40)); },
  };
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    Coord v[8];
    do {
      for (Coord& c : v) c = g(rng);
    } while ((v[0] == v[2] && v[1] == v[3]) || (v[4] == v[6] && v[5] == v[7]));
    for (size_t m = 0; m < maps.size(); ++m) {
      RatPoint a = maps[m](v[0], v[1]), b = maps[m](v[2], v[3]), c = maps[m](v[4], v[5]), d = maps[m](v[6], v[7]);
      SegmentIntersection expected = reference(a, b, c, d);
      ++counts[static_cast<int>(expected.kind)];
      SegmentIntersection got = intersect_segments(a, b, c, d);
      ASSERT_TRUE(same_result(got, expected)) << "case " << i << " map " << m << ": " << str(a, b, c, d)
                                              << "\n  got      " << describe(got) << "\n  expected "
                                              << describe(expected);
      ASSERT_EQ(segments_intersect(a, b, c, d), expected.kind != SegmentMeet::Disjoint)
          << "case " << i << " map " << m << ": " << str(a, b, c, d);
      if (i % 8 == 0) expect_all_orders(a, b, c, d, expected);
      if (got.kind != SegmentMeet::Disjoint) {
        ASSERT_TRUE(on_segment(got.first, a, b));
        ASSERT_TRUE(on_segment(got.first, c, d));
      }
      if (got.kind == SegmentMeet::Overlap) {
        ASSERT_EQ(compare_xy(got.first, got.second), Sign::Negative);
        ASSERT_TRUE(on_segment(got.second, a, b));
        ASSERT_TRUE(on_segment(got.second, c, d));
      }
    }
  }
  EXPECT_GT(counts[0], 1000);
  EXPECT_GT(counts[1], 1000);
  EXPECT_GT(counts[2], 50);
}

TEST(SegmentIntersection, RandomLongSegmentsAgainstReference) {
  std::uint64_t seed = test_seed() + 22;
  std::cout << "[ seed     ] SegmentIntersection.RandomLongSegmentsAgainstReference seed=" << seed << "\n";
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  const Coord L = 2 * kMaxAbsCoord;
  std::uniform_int_distribution<Coord> coord(-L, L), j(-4, 4);
  for (int i = 0; i < 3000; ++i) {
    RatPoint a = P(coord(rng), coord(rng)), b = P(coord(rng), coord(rng));
    // c, d near the line ab (nearly parallel or nearly collinear), or random.
    RatPoint c, d;
    if (i % 2) {
      c = P(a.ix() + j(rng), a.iy() + j(rng));
      d = P(b.ix() + j(rng), b.iy() + j(rng));
    } else {
      c = P(coord(rng), coord(rng));
      d = P(coord(rng), coord(rng));
    }
    if (a == b || c == d) continue;
    SegmentIntersection expected = reference(a, b, c, d);
    SegmentIntersection got = intersect_segments(a, b, c, d);
    ASSERT_TRUE(same_result(got, expected)) << str(a, b, c, d) << "\n  got " << describe(got) << "\n  expected "
                                            << describe(expected);
    ASSERT_EQ(segments_intersect(a, b, c, d), expected.kind != SegmentMeet::Disjoint);
  }
}

// ---- line_intersection ---------------------------------------------------------------------------

TEST(SegmentLineIntersection, ResultLiesExactlyOnBothLines) {
  std::uint64_t seed = test_seed() + 23;
  std::cout << "[ seed     ] SegmentLineIntersection.ResultLiesExactlyOnBothLines seed=" << seed << "\n";
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937_64 rng(seed);
  const Coord L = 2 * kMaxAbsCoord;
  const Coord lim = Coord{1} << detail::kSmallBits;
  std::uniform_int_distribution<Coord> coord(-L, L), smallc(-lim + 1, lim - 1), kind(0, 2);
  auto pt = [&]() -> RatPoint {
    switch (kind(rng)) {
      case 0: return P(coord(rng), coord(rng));
      case 1: return P(smallc(rng), smallc(rng));  // the fast path at its widest
      default: {
        mpq_class x(static_cast<long>(coord(rng)), static_cast<long>((rng() >> 2) | 1));
        mpq_class y(static_cast<long>(coord(rng)), static_cast<long>((rng() >> 2) | 1));
        x.canonicalize();
        y.canonicalize();
        return Q(x, y);
      }
    }
  };
  for (int i = 0; i < 2000; ++i) {
    RatPoint a = pt(), b = pt(), c = pt(), d = pt();
    if (a == b || c == d) continue;
    mpq_class den = (b.x() - a.x()) * (d.y() - c.y()) - (b.y() - a.y()) * (d.x() - c.x());
    if (den == 0) continue;
    RatPoint p = line_intersection(a, b, c, d);
    ASSERT_EQ(orientation(a, b, p), Sign::Zero) << str(a, b, c, d);
    ASSERT_EQ(orientation(c, d, p), Sign::Zero) << str(a, b, c, d);
    ASSERT_EQ(sgn(cross(a, b, p)), 0);
    ASSERT_EQ(sgn(cross(c, d, p)), 0);
    ASSERT_EQ(line_intersection(d, c, b, a), p) << "symmetric in the order of lines and ends";
  }
}

TEST(SegmentLineIntersection, WidestSmallInputsStayExact) {
  // Coordinates just below 2^36 on the __int128 path: numerators near 2^113.
  const Coord m = (Coord{1} << detail::kSmallBits) - 1;
  RatPoint a = P(-m, -m), b = P(m, m - 1), c = P(-m, m), d = P(m, -m + 1);
  ASSERT_TRUE(a.is_small() && b.is_small() && c.is_small() && d.is_small());
  RatPoint p = line_intersection(a, b, c, d);
  SegmentIntersection e = reference(a, b, c, d);
  ASSERT_EQ(e.kind, SegmentMeet::Point);
  EXPECT_EQ(p, e.first);
  // Nearly parallel lines at the widest small coordinates (slopes differ by 1/m): they meet at
  // (0, -1/2), where den = -4m and the numerators are near 2^110.
  RatPoint f = P(-m, -m + 1), h = P(m, m - 2);
  RatPoint q = line_intersection(a, b, f, h);
  EXPECT_EQ(q, Q(frac(0, 1), frac(-1, 2)));
  EXPECT_EQ(orientation(a, b, q), Sign::Zero);
  EXPECT_EQ(orientation(f, h, q), Sign::Zero);
}

TEST(SegmentLineIntersection, ParallelLinesThrowInternalError) {
  EXPECT_THROW(line_intersection(P(0, 0), P(2, 1), P(0, 1), P(4, 3)), InternalError);
  EXPECT_THROW(line_intersection(P(0, 0), P(2, 1), P(4, 2), P(6, 3)), InternalError) << "collinear";
  EXPECT_THROW(line_intersection(Q(frac(1, 3), frac(0, 1)), Q(frac(4, 3), frac(1, 1)), Q(pow2(60), pow2(60)),
                                 Q(pow2(60) + 1, pow2(60) + 1)),
               InternalError);
}

TEST(SegmentLineIntersection, CountsConstructions) {
  KernelCounters counts;
  const CounterScope counting(&counts);
  auto before = counts.constructions;
  intersect_segments(P(0, 0), P(4, 4), P(0, 4), P(4, 0));
  EXPECT_EQ(counts.constructions, before + 1);
  // Degenerate meets return an input point and construct nothing.
  intersect_segments(P(0, 0), P(4, 0), P(2, 0), P(2, 3));
  intersect_segments(P(0, 0), P(4, 2), P(2, 1), P(6, 3));
  EXPECT_EQ(counts.constructions, before + 1);
}

}  // namespace
}  // namespace msum
