// SPDX-License-Identifier: Apache-2.0
// intersecting_pairs: hand cases, and differential tests against an all-pairs scan on degenerate inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "arrangement/sweep_pairs.hpp"
#include "msum/kernel.hpp"
#include "support/generators.hpp"
#include "unit/kernel/kernel_test_util.hpp"

namespace msum::detail {
namespace {

using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
using kernel_test::test_seed;

/// Segments with their own point array, built one segment at a time.
struct Input {
  std::vector<RatPoint> points;
  std::vector<SweepSegment> segments;

  void add(RatPoint p, RatPoint q) {  // by value: p or q may be an element of points
    const auto i = static_cast<std::uint32_t>(points.size());
    points.push_back(std::move(p));
    points.push_back(std::move(q));
    segments.push_back({i, i + 1});
  }
  void add(Coord x0, Coord y0, Coord x1, Coord y1) { add(Point{x0, y0}, Point{x1, y1}); }
};

/// The oracle: every pair, tested with the kernel's segments_intersect (zero-length segments by
/// equality and on_segment).
Pairs brute_force(const Input& in) {
  Pairs out;
  const auto n = static_cast<std::uint32_t>(in.segments.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    const RatPoint &a = in.points[in.segments[i].a], &b = in.points[in.segments[i].b];
    for (std::uint32_t j = i + 1; j < n; ++j) {
      const RatPoint &c = in.points[in.segments[j].a], &d = in.points[in.segments[j].b];
      const bool ab_point = a == b, cd_point = c == d;
      bool meet;
      if (ab_point && cd_point) {
        meet = a == c;
      } else if (ab_point) {
        meet = on_segment(a, c, d);
      } else if (cd_point) {
        meet = on_segment(c, a, b);
      } else {
        meet = segments_intersect(a, b, c, d);
      }
      if (meet) out.emplace_back(i, j);
    }
  }
  return out;
}

Pairs sweep(const Input& in) { return intersecting_pairs(in.points, in.segments); }

/// Seeded uniform integer in [lo, hi] (platform independent).
Coord uniform(std::mt19937_64& rng, Coord lo, Coord hi) {
  const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
  return lo + static_cast<Coord>(rng() % span);
}

/// The sweep's answer must equal the oracle's, also with the segments shuffled and reversed.
void expect_matches_brute_force(const Input& in, std::uint64_t seed) {
  SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(in.segments.size()) + " segments");
  const Pairs expected = brute_force(in);
  ASSERT_EQ(sweep(in), expected);

  // Relabel: a random permutation of the segments, each reversed with probability 1/2.
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  const auto n = static_cast<std::uint32_t>(in.segments.size());
  std::vector<std::uint32_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  Input shuffled{in.points, std::vector<SweepSegment>(n)};
  for (std::uint32_t i = 0; i < n; ++i) {
    SweepSegment s = in.segments[i];
    if (rng() & 1) std::swap(s.a, s.b);
    shuffled.segments[perm[i]] = s;
  }
  Pairs mapped;
  for (auto [i, j] : expected) mapped.emplace_back(std::min(perm[i], perm[j]), std::max(perm[i], perm[j]));
  std::sort(mapped.begin(), mapped.end());
  ASSERT_EQ(sweep(shuffled), mapped);
}

// ---- Hand cases ----------------------------------------------------------------------------

TEST(SweepPairs, EmptyAndSingle) {
  EXPECT_TRUE(sweep({}).empty());
  Input one;
  one.add(0, 0, 3, 1);
  EXPECT_TRUE(sweep(one).empty());
}

TEST(SweepPairs, ProperCrossing) {
  Input in;
  in.add(0, 0, 4, 4);
  in.add(0, 4, 4, 0);
  in.add(5, 0, 6, 0);
  EXPECT_EQ(sweep(in), (Pairs{{0, 1}}));
}

TEST(SweepPairs, ParallelAndCollinearDisjoint) {
  Input in;
  in.add(0, 0, 4, 1);
  in.add(0, 1, 4, 2);
  in.add(8, 2, 12, 3);  // on the line of segment 0, past its end
  EXPECT_TRUE(sweep(in).empty());
}

TEST(SweepPairs, CollinearTouchingOverlappingAndContained) {
  Input in;
  in.add(0, 0, 2, 2);
  in.add(2, 2, 4, 4);  // touches 0 end to end
  in.add(1, 1, 3, 3);  // overlaps both
  in.add(5, 5, 6, 6);  // same line, apart
  in.add(0, 0, 6, 6);  // contains all
  EXPECT_EQ(sweep(in), (Pairs{{0, 1}, {0, 2}, {0, 4}, {1, 2}, {1, 4}, {2, 4}, {3, 4}}));
}

TEST(SweepPairs, TJunctionsAndSharedEnds) {
  Input in;
  in.add(0, 0, 4, 0);
  in.add(2, 0, 2, 3);   // T on 0 from above (vertical)
  in.add(1, -2, 3, 0);  // ends on 0
  in.add(4, 0, 5, 5);   // shares 0's right end
  in.add(2, 3, 6, 3);   // shares 1's top end
  EXPECT_EQ(sweep(in), (Pairs{{0, 1}, {0, 2}, {0, 3}, {1, 4}, {3, 4}}));
}

TEST(SweepPairs, VerticalSegments) {
  Input in;
  in.add(0, 0, 0, 4);
  in.add(0, 2, 0, 6);   // overlaps 0
  in.add(0, 6, 0, 8);   // touches 1 at its top
  in.add(-1, 3, 1, 3);  // crosses 0 and 1
  in.add(-1, 7, 1, 9);  // crosses 2
  in.add(1, 0, 1, 9);   // parallel to them, touches 3 and 4 at their right ends
  EXPECT_EQ(sweep(in), (Pairs{{0, 1}, {0, 3}, {1, 2}, {1, 3}, {2, 4}, {3, 5}, {4, 5}}));
}

TEST(SweepPairs, ManySegmentsThroughOneCrossing) {
  Input in;
  in.add(-2, 0, 2, 0);
  in.add(0, -2, 0, 2);
  in.add(-2, -2, 2, 2);
  in.add(-2, 2, 2, -2);
  in.add(-1, -2, 1, 2);
  EXPECT_EQ(sweep(in), (Pairs{{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {1, 4}, {2, 3}, {2, 4}, {3, 4}}));
}

TEST(SweepPairs, CrossingOnlyFoundAfterTheLinesSeparate) {
  // 0 and 1 cross at (5, 5); 2 lies between them at first and ends before the crossing.
  Input in;
  in.add(0, 0, 10, 10);
  in.add(0, 10, 10, 0);
  in.add(1, 5, 2, 5);
  in.add(7, 5, 8, 5);  // between them again after the crossing
  EXPECT_EQ(sweep(in), (Pairs{{0, 1}}));
}

TEST(SweepPairs, DuplicatesAndReversedCopies) {
  Input in;
  in.add(0, 0, 3, 3);
  in.add(0, 0, 3, 3);
  in.add(3, 3, 0, 0);
  in.add(0, 3, 3, 0);
  EXPECT_EQ(sweep(in), (Pairs{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
}

TEST(SweepPairs, SharedPointIndicesAndZeroLengthSegments) {
  Input in;
  in.points = {Point{0, 0}, Point{4, 0}, Point{2, 0}, Point{2, 0}, Point{0, 0}};
  in.segments = {{0, 1}, {2, 3}, {3, 2}, {4, 0}, {1, 2}};
  // 1 and 2 are the point (2, 0) on 0 and 4; 3 is the point (0, 0), an end of 0.
  EXPECT_EQ(sweep(in), (Pairs{{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 4}}));
}

TEST(SweepPairs, RationalCrossingPoints) {
  Input in;
  in.add(0, 0, 3, 1);
  in.add(0, 1, 3, 0);                                          // crosses 0 at (3/2, 1/2)
  in.add(RatPoint(mpq_class(3, 2), mpq_class(1, 2)), Point{5, 7});  // starts at that crossing
  in.add(RatPoint(mpq_class(1, 3), mpq_class(-1)), RatPoint(mpq_class(8, 3), mpq_class(2)));  // through it
  EXPECT_EQ(sweep(in), (Pairs{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
}

// ---- Differential tests --------------------------------------------------------------------

/// n random segments with ends on the grid [0, g]^2 (g small: many degeneracies), a few of
/// them sharing point indices and a few of zero length.
Input random_grid(std::mt19937_64& rng, int n, Coord g) {
  Input in;
  for (int i = 0; i < n; ++i) {
    const Point p{uniform(rng, 0, g), uniform(rng, 0, g)};
    Point q{uniform(rng, 0, g), uniform(rng, 0, g)};
    if (p == q && rng() % 4 != 0) q.x = (q.x + 1) % (g + 1);  // keep about a quarter of the points
    in.add(p, q);
  }
  // Reuse point indices: some segments start where an earlier one ends.
  for (std::size_t s = 1; s < in.segments.size(); s += 5) in.segments[s].a = in.segments[s - 1].b;
  return in;
}

TEST(SweepPairs, RandomSmallGridsMatchBruteForce) {
  for (int trial = 0; trial < 1500; ++trial) {
    const std::uint64_t seed = test_seed() + static_cast<std::uint64_t>(trial);
    std::mt19937_64 rng(seed);
    const Coord g = 1 + trial % 6;  // grids from 2x2 to 7x7 points
    expect_matches_brute_force(random_grid(rng, 2 + trial % 40, g), seed);
    if (HasFatalFailure()) return;
  }
}

TEST(SweepPairs, RandomLargeGridsMatchBruteForce) {
  for (int trial = 0; trial < 40; ++trial) {
    const std::uint64_t seed = test_seed() + 10000 + static_cast<std::uint64_t>(trial);
    std::mt19937_64 rng(seed);
    const Coord g = trial % 2 == 0 ? 1000 : (Coord{1} << 31) - 1;
    expect_matches_brute_force(random_grid(rng, 50 + 4 * trial, g), seed);
    if (HasFatalFailure()) return;
  }
}

TEST(SweepPairs, BeyondSmallIntegersMatchBruteForce) {
  // Coordinates near 2^50 and rationals with large denominators take the GMP paths.
  for (int trial = 0; trial < 40; ++trial) {
    const std::uint64_t seed = test_seed() + 20000 + static_cast<std::uint64_t>(trial);
    std::mt19937_64 rng(seed);
    Input in;
    const mpz_class big = mpz_class(1) << 50;
    auto coord = [&] {
      mpq_class c(mpz_class(static_cast<unsigned long>(uniform(rng, 0, 8))) * big,
                  mpz_class(static_cast<unsigned long>(uniform(rng, 1, 3))));
      c.canonicalize();
      return c;
    };
    for (int i = 0; i < 30; ++i) in.add(RatPoint(coord(), coord()), RatPoint(coord(), coord()));
    expect_matches_brute_force(in, seed);
    if (HasFatalFailure()) return;
  }
}

TEST(SweepPairs, MidpointsMatchBruteForce) {
  // Ends at grid points and midpoints of grid points (coordinates k / 2): T-junctions at
  // midpoints, overlaps starting at midpoints.
  for (int trial = 0; trial < 300; ++trial) {
    const std::uint64_t seed = test_seed() + 30000 + static_cast<std::uint64_t>(trial);
    std::mt19937_64 rng(seed);
    const Coord g = 2 + trial % 4;
    auto half = [&] { return RatPoint(mpq_class(uniform(rng, 0, 2 * g), 2), mpq_class(uniform(rng, 0, 2 * g), 2)); };
    Input in;
    const int n = 3 + trial % 30;
    for (int i = 0; i < n; ++i) {
      RatPoint p = half(), q = half();
      if (p == q) q = RatPoint(p.x() + 1, p.y());
      in.add(p, q);
    }
    expect_matches_brute_force(in, seed);
    if (HasFatalFailure()) return;
  }
}

TEST(SweepPairs, SegmentsBetweenCrossingPointsMatchBruteForce) {
  // Lines through grid points, cut at their mutual crossings (exact rationals); then random
  // segments between crossing points: many concurrent segments at constructed points.
  for (int trial = 0; trial < 60; ++trial) {
    const std::uint64_t seed = test_seed() + 40000 + static_cast<std::uint64_t>(trial);
    std::mt19937_64 rng(seed);
    std::vector<std::pair<RatPoint, RatPoint>> lines;
    for (int i = 0; i < 6; ++i) {
      const Point p{uniform(rng, 0, 6), uniform(rng, 0, 6)};
      Point q{uniform(rng, 0, 6), uniform(rng, 0, 6)};
      if (p == q) q.y += 1;
      lines.emplace_back(p, q);
    }
    std::vector<RatPoint> crossings;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      for (std::size_t j = i + 1; j < lines.size(); ++j) {
        const auto &[a, b] = lines[i];
        const auto &[c, d] = lines[j];
        if (cross_sign(a, b, c, d) != Sign::Zero) crossings.push_back(line_intersection(a, b, c, d));
      }
    }
    if (crossings.size() < 2) continue;
    Input in;
    for (int s = 0; s < 40; ++s) {
      const RatPoint& p = crossings[rng() % crossings.size()];
      const RatPoint& q = crossings[rng() % crossings.size()];
      in.add(p, q);  // zero length now and then
    }
    expect_matches_brute_force(in, seed);
    if (HasFatalFailure()) return;
  }
}

TEST(SweepPairs, FansThroughOnePointMatchBruteForce) {
  for (int trial = 0; trial < 100; ++trial) {
    const std::uint64_t seed = test_seed() + 50000 + static_cast<std::uint64_t>(trial);
    std::mt19937_64 rng(seed);
    const Point c{uniform(rng, -3, 3), uniform(rng, -3, 3)};
    Input in;
    for (int s = 0; s < 30; ++s) {
      const Point d{uniform(rng, -3, 3), uniform(rng, -3, 3)};
      if (d == Point{0, 0}) continue;
      switch (rng() % 3) {
        case 0: in.add(c, c + d); break;                                  // a spike from c
        case 1: in.add(c - d, c + d); break;                              // through c
        default: in.add(c + d, c + d + d + Point{0, trial % 2}); break;  // on a ray from c, or near it
      }
    }
    expect_matches_brute_force(in, seed);
    if (HasFatalFailure()) return;
  }
}


TEST(SweepPairs, ConvexPolygonBoundariesMatchBruteForce) {
  // Several random convex polygons; their edges share ends (consecutive edges, indices shared
  // as in a ring) and cross, touch and overlap the edges of the others.
  for (int trial = 0; trial < 150; ++trial) {
    const std::uint64_t seed = test_seed() + 60000 + static_cast<std::uint64_t>(trial);
    std::mt19937_64 rng(seed);
    const Coord g = trial % 3 == 0 ? 6 : 60;
    Input in;
    for (int poly = 0; poly < 4; ++poly) {
      std::vector<Point> pts;
      for (int i = 0; i < 12; ++i) pts.push_back({uniform(rng, 0, g), uniform(rng, 0, g)});
      const std::vector<Point> hull = gen::convex_hull(pts);
      if (hull.size() < 3) continue;
      const auto base = static_cast<std::uint32_t>(in.points.size());
      for (const Point& p : hull) in.points.emplace_back(p);
      const auto m = static_cast<std::uint32_t>(hull.size());
      for (std::uint32_t i = 0; i < m; ++i) in.segments.push_back({base + i, base + (i + 1) % m});
    }
    expect_matches_brute_force(in, seed);
    if (HasFatalFailure()) return;
  }
}

TEST(SweepPairs, LongNearlyParallelSegmentsMatchBruteForce) {
  for (int trial = 0; trial < 40; ++trial) {
    const std::uint64_t seed = test_seed() + 70000 + static_cast<std::uint64_t>(trial);
    std::mt19937_64 rng(seed);
    Input in;
    for (Coord i = 0; i < 60; ++i) {
      // Slopes differ by a few parts in 10^6: a few pairs cross, far from their ends.
      in.add(0, 1000 * i + uniform(rng, 0, 3), 1'000'000, 1000 * i + 999 + uniform(rng, -1500, 1500));
    }
    expect_matches_brute_force(in, seed);
    if (HasFatalFailure()) return;
  }
}

TEST(SweepPairs, DuplicatedSegmentsMatchBruteForce) {
  for (int trial = 0; trial < 200; ++trial) {
    const std::uint64_t seed = test_seed() + 80000 + static_cast<std::uint64_t>(trial);
    std::mt19937_64 rng(seed);
    Input in = random_grid(rng, 2 + trial % 12, 3 + trial % 5);
    const std::size_t n = in.segments.size();
    for (std::size_t copy = 0; copy < 2 * n; ++copy) {
      const SweepSegment s = in.segments[rng() % n];
      if (rng() & 1) {
        in.segments.push_back(s);
      } else {
        in.add(in.points[s.b], in.points[s.a]);  // the same segment by value, new indices, reversed
      }
    }
    expect_matches_brute_force(in, seed);
    if (HasFatalFailure()) return;
  }
}

TEST(SweepPairs, HorizontalVerticalGridReportsEveryCrossing) {
  Input in;
  const Coord m = 30;
  for (Coord i = 0; i < m; ++i) in.add(0, 2 * i, 2 * m, 2 * i);  // horizontals
  for (Coord i = 0; i < m; ++i) in.add(2 * i + 1, -1, 2 * i + 1, 2 * m);  // verticals
  const Pairs got = sweep(in);
  EXPECT_EQ(got.size(), static_cast<std::size_t>(m * m));
  EXPECT_EQ(got, brute_force(in));
}

}  // namespace
}  // namespace msum::detail
