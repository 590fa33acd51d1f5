// SPDX-License-Identifier: Apache-2.0
// The applications against CGAL 5.5: containment by the formula IFP = (P - q) \ ((B \ P) + (-Q)),
// separation by the distance from the origin to the boundary of P + (-Q), and every no-fit polygon
// of the ESICUP instances and of a rotated instance built here equal to CGAL's A + -(B - b0).
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "msum/apps.hpp"
#include "msum/io.hpp"
#include "msum/nesting.hpp"
#include "oracle/cgal_bridge.hpp"
#include "support/exact_region.hpp"
#include "support/generators.hpp"

namespace msum::oracle {
namespace {

Ring negated_ring(const Ring& r) {
  Ring out;
  for (const Point& p : r) out.push_back({-p.x, -p.y});
  return out;
}

RatPolygonSet rat_set(const std::vector<Ring>& rings) {
  RatPolygonWithHoles p;
  p.outer = to_rat_ring(rings[0]);
  for (std::size_t i = 1; i < rings.size(); ++i) p.holes.push_back(to_rat_ring(rings[i]));
  return {p};
}

// CGAL's sum region (one polygon with holes: its counter-clockwise ring and its clockwise ones).
RatPolygonWithHoles polygon_of(const QRegion& region) {
  RatPolygonWithHoles out;
  int outers = 0;
  for (const QRing& ring : region) {
    RatRing r;
    for (const QPoint& q : ring) r.push_back(RatPoint(q.x, q.y));
    if (sgn(twice_area(ring)) > 0) {
      out.outer = std::move(r);
      ++outers;
    } else {
      out.holes.push_back(std::move(r));
    }
  }
  EXPECT_EQ(outers, 1);
  return out;
}

std::vector<Ring> container(int k) {
  switch (k % 3) {
    case 0: return gen::random_simple(8 + k % 7, 100 + static_cast<std::uint64_t>(k), 40);
    case 1: return gen::comb(2 + k % 4, 200 + static_cast<std::uint64_t>(k), 40);
    default: return gen::star(4 + k % 5, 300 + static_cast<std::uint64_t>(k), 40);
  }
}

std::vector<Ring> small_piece(int k) {
  switch (k % 3) {
    case 0: return {{{0, 0}, {4, 0}, {4, 3}, {0, 3}}};
    case 1: return gen::random_simple(5, 400 + static_cast<std::uint64_t>(k), 4);
    default: return {{{0, 0}, {5, 0}, {0, 2}}};
  }
}

TEST(AppsOracle, ContainmentEqualsCgalsFormula) {
  int nonempty = 0;
  for (int k = 0; k < 18; ++k) {
    const std::vector<Ring> p = container(k), q = small_piece(k);
    SCOPED_TRACE("container " + std::to_string(k));
    auto mine = containment(rat_set(p), rat_set(q));
    ASSERT_TRUE(mine.ok());
    // B \ P for a box B exceeding P by more than Q's diameter, its sum with -Q, and (P - q) minus it.
    Coord lo_x = p[0][0].x, lo_y = p[0][0].y, hi_x = lo_x, hi_y = lo_y;
    for (const Point& v : p[0]) {
      lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x), lo_y = std::min(lo_y, v.y), hi_y = std::max(hi_y, v.y);
    }
    const Coord m = 20;
    const std::vector<std::vector<Ring>> box = {{{{lo_x - m, lo_y - m}, {hi_x + m, lo_y - m}, {hi_x + m, hi_y + m}, {lo_x - m, hi_y + m}}}};
    const CgalBoolean frame = cgal_boolean(CgalPolygonSet(box), CgalPolygonSet(std::vector<std::vector<Ring>>{p}),
                                           BooleanOp::Difference);
    ASSERT_TRUE(frame.ok) << frame.error;
    std::vector<RatPolygonWithHoles> sums;
    const CgalPolygon minus_q(std::vector<Ring>{negated_ring(q[0])});
    for (const RatPolygonWithHoles& f : frame.polygons) {
      std::vector<Ring> rings{Ring{}};
      for (const RatPoint& v : f.outer) rings[0].push_back(v.to_point());
      for (const RatRing& h : f.holes) {
        rings.emplace_back();
        for (const RatPoint& v : h) rings.back().push_back(v.to_point());
      }
      const CgalSum sum = cgal_minkowski_sum(CgalPolygon(rings), minus_q, CgalMethod::ReducedConvolution);
      ASSERT_TRUE(sum.ok) << sum.error;
      sums.push_back(polygon_of(sum.region));
    }
    Ring shifted;
    for (const Point& v : p[0]) shifted.push_back({v.x - q[0][0].x, v.y - q[0][0].y});
    const CgalBoolean ifp = cgal_boolean(CgalPolygonSet(std::vector<std::vector<Ring>>{{shifted}}), CgalPolygonSet(sums),
                                         BooleanOp::Difference);
    ASSERT_TRUE(ifp.ok) << ifp.error;
    const RegionDiff diff = compare_regions(region_of(mine.value().region), region_of(ifp.polygons));
    EXPECT_TRUE(diff.equal()) << diff.describe("msum", "CGAL");
    nonempty += !mine.value().region.empty();
  }
  EXPECT_GT(nonempty, 6);
}

// The squared distance from the origin to the segment [a, b].
mpq_class distance2_to(const QPoint& a, const QPoint& b) {
  const mpq_class dx = b.x - a.x, dy = b.y - a.y;
  mpq_class t = -(a.x * dx + a.y * dy) / (dx * dx + dy * dy);
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const mpq_class x = a.x + t * dx, y = a.y + t * dy;
  return x * x + y * y;
}

TEST(AppsOracle, SeparationIsTheDistanceToTheSumsBoundary) {
  int overlapping = 0;
  for (int k = 0; k < 24; ++k) {
    const std::vector<Ring> p = gen::random_simple(6 + k % 9, 500 + static_cast<std::uint64_t>(k), 20);
    const std::vector<Ring> q = gen::random_simple(4 + k % 5, 600 + static_cast<std::uint64_t>(k), 12);
    SCOPED_TRACE("pair " + std::to_string(k));
    auto mine = separation(rat_set(p), rat_set(q));
    ASSERT_TRUE(mine.ok());
    const CgalSum sum = cgal_minkowski_sum(CgalPolygon(p), CgalPolygon(std::vector<Ring>{negated_ring(q[0])}),
                                           CgalMethod::ReducedConvolution);
    ASSERT_TRUE(sum.ok) << sum.error;
    std::optional<mpq_class> d2;
    for (const QRing& ring : sum.region) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const mpq_class d = distance2_to(ring[i], ring[(i + 1) % ring.size()]);
        if (!d2 || d < *d2) d2 = d;
      }
    }
    ASSERT_TRUE(d2.has_value());
    if (!mine.value().overlapping) {
      EXPECT_EQ(mine.value().length2, 0);
      continue;
    }
    ++overlapping;
    // The nearest free placement is on the sum's boundary, or nearer on its tight set.
    if (mine.value().space.tight.empty()) {
      EXPECT_EQ(mine.value().length2, *d2);
    } else {
      EXPECT_LE(mine.value().length2, *d2);
    }
  }
  EXPECT_GT(overlapping, 10);
}

// ---- No-fit polygons: NFP(a, b) = A + -(B - b0), each against CGAL's reduced convolution -------

mpq_class fraction(long num, long den) {
  mpq_class v(num, den);
  v.canonicalize();
  return v;
}

// The shape turned by `degrees` about the origin, computed here: quarter turns by their integer
// (cos, sin), other angles by the rational (cos, sin) msum chose, checked to be a rotation.
RatRing turned(const RatRing& shape, const mpq_class& degrees, const Rotation& chosen) {
  mpq_class c, s;
  const mpq_class turns = degrees / 90;
  if (turns.get_den() == 1) {
    static const int kCosSin[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    mpz_class k = turns.get_num() % 4;
    if (k < 0) k += 4;
    c = kCosSin[k.get_si()][0];
    s = kCosSin[k.get_si()][1];
    EXPECT_TRUE(chosen.exact) << degrees.get_str();
    EXPECT_EQ(chosen.cos, c) << degrees.get_str();
    EXPECT_EQ(chosen.sin, s) << degrees.get_str();
  } else {
    EXPECT_FALSE(chosen.exact) << degrees.get_str();
    EXPECT_EQ(chosen.cos * chosen.cos + chosen.sin * chosen.sin, 1) << degrees.get_str();
    c = chosen.cos;
    s = chosen.sin;
  }
  RatRing out;
  for (const RatPoint& v : shape) {
    const mpq_class x = v.x(), y = v.y();
    out.push_back(RatPoint(c * x - s * y, s * x + c * y));
  }
  return out;
}

// Every oriented item's shape, turned by the test (and compared with msum's).
std::vector<RatRing> oriented_shapes(const NestingInstance& instance, const NfpSet& set) {
  std::vector<RatRing> out;
  for (const NestingItem& item : instance.items) {
    for (const mpq_class& degrees : item.orientations) {
      const std::size_t k = out.size();
      if (k >= set.oriented.size()) {
        ADD_FAILURE() << "fewer oriented items than orientations";
        return out;
      }
      out.push_back(turned(item.shape, degrees, set.oriented[k].rotation));
      EXPECT_EQ(out.back(), set.oriented[k].shape) << "oriented item " << k;
    }
  }
  EXPECT_EQ(out.size(), set.oriented.size());
  return out;
}

// The rings times `scale`, on CGAL's integer grid: every coordinate must become an integer Coord.
Ring scaled_ring(const RatRing& ring, const mpz_class& scale) {
  Ring out;
  for (const RatPoint& v : ring) {
    const mpq_class x = v.x() * scale, y = v.y() * scale;
    const bool on_grid = x.get_den() == 1 && y.get_den() == 1 && x.get_num().fits_slong_p() && y.get_num().fits_slong_p();
    EXPECT_TRUE(on_grid) << v.to_string() << " times " << scale.get_str();
    out.push_back({on_grid ? x.get_num().get_si() : 0, on_grid ? y.get_num().get_si() : 0});
  }
  return out;
}

RatPolygonSet scaled_set(RatPolygonSet set, const mpz_class& scale) {
  const auto scale_ring = [&](RatRing& ring) {
    for (RatPoint& v : ring) v = RatPoint(v.x() * scale, v.y() * scale);
  };
  for (RatPolygonWithHoles& p : set) {
    scale_ring(p.outer);
    for (RatRing& h : p.holes) scale_ring(h);
  }
  return set;
}

// Compares every NFP of `set` with CGAL's A + -(B - b0) for the shapes turned by the test, all
// scaled by their common denominator; returns how many are equal.
std::size_t nfps_equal_to_cgal(const NfpSet& set, const std::vector<RatRing>& shapes, const std::string& name) {
  const std::size_t n = shapes.size();
  EXPECT_EQ(set.nfps.size(), n * n) << name;
  mpz_class scale = 1;
  for (const RatRing& ring : shapes) {
    for (const RatPoint& v : ring) {
      mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), v.x().get_den_mpz_t());
      mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), v.y().get_den_mpz_t());
    }
  }
  std::vector<CgalPolygon> a, minus_b;
  for (const RatRing& ring : shapes) {
    a.emplace_back(std::vector<Ring>{scaled_ring(ring, scale)});
    const RatPoint b0 = ring[0];
    RatRing mr;  // -(B - b0)
    for (const RatPoint& v : ring) mr.push_back(RatPoint(b0.x() - v.x(), b0.y() - v.y()));
    minus_b.emplace_back(std::vector<Ring>{scaled_ring(mr, scale)});
  }
  std::size_t equal = 0;
  for (std::size_t k = 0; k < set.nfps.size() && k < n * n; ++k) {
    const NoFitPolygon& nfp = set.nfps[k];
    EXPECT_EQ(nfp.a, k / n) << name << " pair " << k;
    EXPECT_EQ(nfp.b, k % n) << name << " pair " << k;
    const CgalSum check = cgal_minkowski_sum(a[k / n], minus_b[k % n], CgalMethod::ReducedConvolution);
    EXPECT_TRUE(check.ok) << name << " pair " << k << ": " << check.error;
    const RegionDiff diff = compare_regions(region_of(scaled_set(nfp.polygons, scale)), check.region);
    EXPECT_TRUE(diff.equal()) << name << " pair " << k << " (oriented items " << k / n << ", " << k % n
                              << "): " << diff.describe("msum", "CGAL");
    equal += check.ok && diff.equal();
  }
  return equal;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(NfpOracle, EveryEsicupNfpEqualsCgal) {
  for (const char* name : {"albano", "shirts", "trousers"}) {
    const auto t0 = std::chrono::steady_clock::now();
    auto instance = parse_nesting_file(std::string(MSUM_TEST_DATA) + "/esicup/" + name + ".json");
    ASSERT_TRUE(instance.ok()) << instance.error().describe();
    NfpOptions options;
    options.threads = 2;
    auto set = no_fit_polygons(instance.value(), options);
    ASSERT_TRUE(set.ok()) << set.error().describe();
    const std::vector<RatRing> shapes = oriented_shapes(instance.value(), set.value());
    ASSERT_GE(shapes.size(), 16u) << name;  // 8 or 17 items, each at 0 and 180 degrees
    EXPECT_GT(set.value().from_cache, 0u) << name;  // cached and mirrored NFPs are compared too
    EXPECT_EQ(nfps_equal_to_cgal(set.value(), shapes, name), shapes.size() * shapes.size()) << name;
    std::cout << "[nfp] " << name << ": " << shapes.size() * shapes.size() << " NFPs in " << seconds_since(t0) << " s\n";
  }
}

TEST(NfpOracle, RotatedInstanceWithANotchEqualsCgal) {
  // N: an 8 x 5 block with a notch, 2 wide from its floor y = 2 up to y = 4, then widening to 3
  // at the top (two reflex vertices at the floor), in quarter turns and at 30 degrees (a rational
  // rotation); S: a 2 x 2 square, which slides in the notch touching both walls; T: a triangle
  // with a half-integer vertex, its reference (1, 1) off the origin, at 180 and -90 degrees.
  NestingInstance in;
  in.name = "rotated";
  in.items.push_back({"N", 1, {0, 90, 180, 270, 30},
                      {RatPoint(0, 0), RatPoint(8, 0), RatPoint(8, 5), RatPoint(fraction(11, 2), 5), RatPoint(5, 4),
                       RatPoint(5, 2), RatPoint(3, 2), RatPoint(3, 4), RatPoint(fraction(5, 2), 5), RatPoint(0, 5)}});
  in.items.push_back({"S", 2, {0, 270}, {RatPoint(0, 0), RatPoint(2, 0), RatPoint(2, 2), RatPoint(0, 2)}});
  in.items.push_back({"T", 1, {180, -90}, {RatPoint(1, 1), RatPoint(5, 1), RatPoint(fraction(5, 2), 4)}});
  in.strip_height = 12;
  const auto t0 = std::chrono::steady_clock::now();
  NfpOptions options;
  options.threads = 2;
  auto set = no_fit_polygons(in, options);
  ASSERT_TRUE(set.ok()) << set.error().describe();
  const NfpSet& s = set.value();
  const std::vector<RatRing> shapes = oriented_shapes(in, s);
  ASSERT_EQ(shapes.size(), 9u);
  // The 30-degree turn is a rational rotation near 30 degrees: sin in (12/25, 13/25), cos > sin.
  const Rotation& r = s.oriented[4].rotation;
  EXPECT_FALSE(r.exact);
  EXPECT_TRUE(r.sin > fraction(12, 25) && r.sin < fraction(13, 25) && r.cos > r.sin)
      << r.cos.get_str() << ", " << r.sin.get_str();
  EXPECT_NE(shapes[4][3].x().get_den(), 1);  // off the integer grid
  EXPECT_EQ(nfps_equal_to_cgal(s, shapes, "rotated"), 81u);
  // The notch is a zero-width passage of NFP(N, S), which CGAL's regularised sum leaves out: S's
  // reference at x = 3, from the floor y = 2 up to y = 4, where the walls start to widen.
  const std::vector<std::pair<RatPoint, RatPoint>> passage{{RatPoint(3, 2), RatPoint(3, 4)}};
  EXPECT_EQ(s.nfps[0 * 9 + 5].tight.segments, passage);
  EXPECT_TRUE(s.nfps[0 * 9 + 5].tight.points.empty());
  std::cout << "[nfp] rotated: 81 NFPs in " << seconds_since(t0) << " s\n";
}

}  // namespace
}  // namespace msum::oracle
