// SPDX-License-Identifier: Apache-2.0
// The tight set against an independent check: every reported tight point, and points along every
// tight segment, lie in P + Q (the point oracle) while P and z - Q meet without overlapping (their
// intersection, by the Boolean engine, has no area but is not empty); sampled interior points of
// the sum off T do overlap. Exact fits in pockets, slots, keyholes and holes, under shears
// (a linear map A commutes with the sum: T(AP, AQ) = A T(P, Q)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "msum/boolean.hpp"
#include "property/property_support.hpp"

namespace msum::prop {
namespace {

struct Shear {
  Coord a, b, c, d;  // (x, y) -> (a x + b y, c x + d y), determinant 1
};
constexpr Shear kShears[] = {{1, 0, 0, 1}, {1, 2, 0, 1}, {2, 1, 1, 1}};

Ring sheared(const Ring& r, Shear s) {
  Ring out;
  for (const Point& p : r) out.push_back({s.a * p.x + s.b * p.y, s.c * p.x + s.d * p.y});
  return out;
}
RatPoint sheared(const RatPoint& p, Shear s) {
  return RatPoint(mpq_class(s.a * p.x() + s.b * p.y()), mpq_class(s.c * p.x() + s.d * p.y()));
}
TightSet sheared(const TightSet& t, Shear s) {
  TightSet out;
  for (const RatPoint& p : t.points) out.points.push_back(sheared(p, s));
  for (const auto& [u, v] : t.segments) {
    RatPoint a = sheared(u, s), b = sheared(v, s);
    if (compare_xy(b, a) == Sign::Negative) std::swap(a, b);
    out.segments.emplace_back(a, b);
  }
  std::sort(out.points.begin(), out.points.end(), RatPointLess());
  std::sort(out.segments.begin(), out.segments.end(), [](const auto& x, const auto& y) {
    const Sign s1 = compare_xy(x.first, y.first);
    return s1 != Sign::Zero ? s1 == Sign::Negative : compare_xy(x.second, y.second) == Sign::Negative;
  });
  return out;
}

PolygonSet set_of(const std::vector<std::vector<Ring>>& polygons, Shear s) {
  std::vector<PolygonWithHoles> out;
  for (const std::vector<Ring>& rings : polygons) {
    std::vector<Ring> moved;
    for (const Ring& r : rings) moved.push_back(sheared(r, s));
    out.push_back(PolygonWithHoles::from_rings(std::move(moved)).take());
  }
  return PolygonSet(std::move(out));
}

RatPolygonSet rat(const PolygonSet& s) {
  RatPolygonSet out;
  for (const PolygonWithHoles& p : s.polygons()) out.push_back(to_rat(p));
  return out;
}

// P meets z - Q: intersection (closed sets) not empty; overlap: it has area.
struct Contact {
  bool meets, overlaps;
};
Contact contact(const RatPolygonSet& p, const RatPolygonSet& q, const RatPoint& z) {
  const BooleanResult r = boolean_operation(p, translated(negated(q), z), BooleanOp::Intersection);
  return {!r.polygons.empty() || !r.degenerate.empty(), !r.polygons.empty()};
}

struct Case {
  const char* name;
  std::vector<std::vector<Ring>> p, q;
  std::size_t points, segments;  // expected sizes of T (kAny: not checked)
};
constexpr std::size_t kAny = SIZE_MAX;

std::vector<Case> cases() {
  const Ring sq = {{-5, -5}, {5, -5}, {5, 5}, {-5, 5}};
  return {
      {"slot as wide as Q", {{{{0, 0}, {30, 0}, {30, 20}, {20, 20}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}}}, {{sq}}, 0, 1},
      {"hole Q fits exactly", {{{{0, 0}, {30, 0}, {30, 30}, {0, 30}}, {{10, 10}, {10, 20}, {20, 20}, {20, 10}}}}, {{sq}}, 1, 0},
      {"triangular hole a triangle fits", {{{{0, 0}, {40, 0}, {40, 40}, {0, 40}}, {{16, 20}, {20, 8}, {24, 20}}}},
       {{{{-4, 0}, {4, 0}, {0, 12}}}}, 1, 0},
      {"keyhole: slot into a round-ish chamber",
       {{{{0, 0}, {60, 0}, {60, 60}, {35, 60}, {35, 40}, {45, 40}, {45, 20}, {15, 20}, {15, 40}, {25, 40}, {25, 60}, {0, 60}}}},
       {{{{-5, -5}, {5, -5}, {5, 5}, {-5, 5}}}}, 0, 1},
      {"two Q components in two slots",
       {{{{0, 0}, {50, 0}, {50, 20}, {40, 20}, {40, 10}, {30, 10}, {30, 20}, {20, 20}, {20, 10}, {10, 10}, {10, 20}, {0, 20}}}},
       {{sq}, {{{15, -5}, {25, -5}, {25, 5}, {15, 5}}}}, kAny, kAny},
  };
}

TEST(PropertyTightOracle, TightPointsTouchAndOtherInteriorPointsOverlap) {
  for (const Case& c : cases()) {
    std::optional<TightSet> unsheared;
    for (const Shear& s : kShears) {
      SCOPED_TRACE(std::string(c.name) + ", shear (" + std::to_string(s.a) + " " + std::to_string(s.b) + "; " +
                   std::to_string(s.c) + " " + std::to_string(s.d) + ")");
      const PolygonSet p = set_of(c.p, s), q = set_of(c.q, s);
      std::optional<TightSet> tight;
      std::vector<RatPolygonWithHoles> sum;
      for (SumMethod m : {SumMethod::Auto, SumMethod::ReducedConvolution, SumMethod::FullConvolution,
                          SumMethod::Decomposition}) {
        SumOptions o;
        o.method = m;
        o.tight_set = true;
        SumResult r = minkowski_sum(p, q, o).take();
        if (!tight) {
          tight = r.tight;
          sum = r.polygons;
        }
        EXPECT_EQ(r.tight, *tight) << to_string(m);
      }
      if (c.points != kAny) {
        EXPECT_EQ(tight->points.size(), c.points);
      }
      if (c.segments != kAny) {
        EXPECT_EQ(tight->segments.size(), c.segments);
      }
      if (!unsheared) {
        unsheared = tight;
      } else {
        EXPECT_EQ(*tight, sheared(*unsheared, s)) << "T(AP, AQ) = A T(P, Q)";
      }
      const RatPolygonSet rp = rat(p), rq = rat(q);
      const oracle::QRegion qp = oracle::region_of(p), qq = oracle::region_of(q);
      auto check_tight = [&](const RatPoint& z) {
        EXPECT_TRUE(oracle::in_minkowski_sum(qp, qq, to_q(z))) << z.to_string();
        const Contact k = contact(rp, rq, z);
        EXPECT_TRUE(k.meets && !k.overlaps) << "at the tight point " << z.to_string();
      };
      for (const RatPoint& z : tight->points) check_tight(z);
      for (const auto& [u, v] : tight->segments) {
        for (int k = 0; k <= 4; ++k) {
          const mpq_class t(k, 4);
          check_tight(RatPoint(u.x() + t * (v.x() - u.x()), u.y() + t * (v.y() - u.y())));
        }
      }
      // Interior points of the sum off T overlap.
      const oracle::QRegion qsum = oracle::region_of(sum);
      int checked = 0;
      for (const oracle::QPoint& z : probe_points(sum, 40, 5)) {
        if (oracle::locate(qsum, z) != oracle::Where::Inside) continue;
        const RatPoint w(z.x, z.y);
        bool on_t = std::find(tight->points.begin(), tight->points.end(), w) != tight->points.end();
        for (const auto& [u, v] : tight->segments) on_t = on_t || on_segment(w, u, v);
        if (on_t) continue;
        EXPECT_TRUE(contact(rp, rq, w).overlaps) << "interior point off T without overlap: " << w.to_string();
        ++checked;
      }
      EXPECT_GT(checked, 5);
    }
  }
}

// The tight set read off the reduced convolution's map against the one read off the full
// arrangement of all convex sums (tight_set_of_convex: other candidates, the same membership
// test), on generated pairs and on the cases above under shears.
TEST(PropertyTightOracle, ConvolutionMapAgreesWithTheArrangementOfTheConvexSums) {
  auto check = [](const PolygonSet& p, const PolygonSet& q, const std::string& what) {
    SCOPED_TRACE(what);
    SumOptions o;
    o.tight_set = true;
    const SumResult r = minkowski_sum(p, q, o).take();
    DecompositionOptions slab;
    slab.method = DecompositionMethod::Slab;
    const Decomposition dp = decompose(p, slab).take(), dq = decompose(q, slab).take();
    std::vector<ConvexPiece> sums;
    for (const ConvexPiece& a : dp.pieces)
      for (const ConvexPiece& b : dq.pieces) sums.push_back(convex_sum(a, b));
    EXPECT_EQ(r.tight, tight_set_of_convex(sums));
  };
  for (const Case& c : cases()) {
    for (const Shear& s : kShears) check(set_of(c.p, s), set_of(c.q, s), c.name);
  }
  for (const CasePair& pair : family_pairs(14, 8, {1, 2})) check(pair.p.set, pair.q.set, pair.describe());
}

}  // namespace
}  // namespace msum::prop
