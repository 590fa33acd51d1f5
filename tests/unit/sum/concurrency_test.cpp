// SPDX-License-Identifier: Apache-2.0
// minkowski_sum from four threads at once: every result and predicate count equals the serial one.
//
// Also run under ThreadSanitizer by scripts/test.sh (--gtest_filter='Concurrency*'), which reports
// any data race: shared mutable state in the kernel (lazily built points, global counters).
#include <gtest/gtest.h>

#include <atomic>
#include <latch>
#include <string>
#include <thread>
#include <vector>

#include "msum/boolean.hpp"
#include "msum/io.hpp"
#include "msum/sum.hpp"
#include "support/test_polygons.hpp"

namespace msum {
namespace {

constexpr int kThreads = 4;

PolygonSet load(const std::string& name) {
  return PolygonSet({PolygonWithHoles::from_rings(testdata::load_cgal_test(name)).take()});
}

struct Case {
  std::string name;
  PolygonSet p, q;
  SumOptions options;
};

SumOptions options(DecompositionMethod method, UnionMethod union_method, bool tight) {
  SumOptions o;
  o.method = SumMethod::Decomposition;
  o.decomposition_p.method = o.decomposition_q.method = method;
  o.union_method = union_method;
  o.tight_set = tight;
  return o;
}

// Small pairs (the TSan run pays ~10x), with Steiner points (homogeneous crossings), holes and
// tight features, over several decompositions and all three unions.
std::vector<Case> cases() {
  const PolygonSet knife = load("knife_part2.dat"), random = load("random_part2.dat");
  const PolygonSet pwh = load("pwh3.dat"), robot = load("small_robot.dat");
  const PolygonSet convex = load("small_convex_robot.dat"), l_shape = load("l_shape.dat");
  const PolygonSet square = load("deg_square.dat");
  using D = DecompositionMethod;
  using U = UnionMethod;
  return {
      {"random+robot/angle-bisector/dc", random, robot, options(D::AngleBisector, U::DivideConquer, false)},
      {"knife+l/slab/arr/tight", knife, l_shape, options(D::Slab, U::Arrangement, true)},
      {"pwh3+convex/kd/inc/tight", pwh, convex, options(D::Kd, U::Incremental, true)},
      {"robot+knife/min-convex/dc/tight", robot, knife, options(D::MinConvex, U::DivideConquer, true)},
      {"square+pwh3/angle-bisector/arr/tight", square, pwh, options(D::AngleBisector, U::Arrangement, true)},
  };
}

// Everything a result is compared on: canonical polygons and tight set as exact text, and the
// predicate counts (each thread must count exactly its own work).
std::string fingerprint(const Result<SumResult>& r) {
  if (!r) return "error: " + r.error().describe();
  const SumResult& s = r.value();
  return write_json(s.polygons, nullptr, s.has_tight_set ? &s.tight : nullptr) +
         " filtered=" + std::to_string(s.stats.predicates_filtered) + " exact=" + std::to_string(s.stats.predicates_exact) +
         " constructions=" + std::to_string(s.stats.constructions);
}

// Runs body(thread) on kThreads threads released together.
template <class Body>
void run_together(Body body) {
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      body(t);
    });
  }
  for (std::thread& th : threads) th.join();
}

TEST(Concurrency, SumsFromFourThreadsMatchTheSerialResults) {
  const std::vector<Case> all = cases();
  std::vector<std::string> expected;
  for (const Case& c : all) expected.push_back(fingerprint(minkowski_sum(c.p, c.q, c.options)));
  for (std::size_t i = 0; i < all.size(); ++i) ASSERT_EQ(expected[i].rfind("error", 0), std::string::npos) << expected[i];

  constexpr int kRounds = 3;
  std::vector<std::vector<std::string>> got(kThreads);
  run_together([&](int t) {
    for (int round = 0; round < kRounds; ++round) {
      for (std::size_t k = 0; k < all.size(); ++k) {
        const std::size_t i = (k + static_cast<std::size_t>(t)) % all.size();  // threads out of step
        got[t].push_back(all[i].name + ": " + fingerprint(minkowski_sum(all[i].p, all[i].q, all[i].options)));
      }
    }
  });
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(got[t].size(), kRounds * all.size());
    for (std::size_t n = 0; n < got[t].size(); ++n) {
      const std::size_t i = (n % all.size() + static_cast<std::size_t>(t)) % all.size();
      EXPECT_EQ(got[t][n], all[i].name + ": " + expected[i]) << "thread " << t << ", run " << n;
    }
  }
}

// A caller's own counters, installed on its thread, see exactly the work of its own sums.
TEST(Concurrency, EachThreadCountsItsOwnWork) {
  const std::vector<Case> all = cases();
  std::vector<KernelCounters> counted(kThreads), reported(kThreads);
  run_together([&](int t) {
    const CounterScope scope(&counted[t]);
    for (int k = 0; k <= t; ++k) {  // thread t does t + 1 sums: different totals per thread
      const Case& c = all[static_cast<std::size_t>(k) % all.size()];
      Result<SumResult> r = minkowski_sum(c.p, c.q, c.options);
      ASSERT_TRUE(r.ok());
      reported[t].filtered += r.value().stats.predicates_filtered;
      reported[t].exact += r.value().stats.predicates_exact;
      reported[t].constructions += r.value().stats.constructions;
    }
  });
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(counted[t], reported[t]) << "thread " << t;
    EXPECT_GT(counted[t].filtered, 0u);
  }
  EXPECT_EQ(active_counters(), nullptr) << "no context leaks out of a scope";
}

// Threads share one set of convex sums (with rational Steiner points and homogeneous crossings)
// and unite it at once: reading a point must not change it.
TEST(Concurrency, SharedConvexSumsUnitedFromFourThreads) {
  SumOptions o = options(DecompositionMethod::AngleBisector, UnionMethod::Arrangement, false);
  o.keep_details = true;
  const PolygonSet p = load("random_part2.dat"), q = load("knife_part2.dat");
  const SumResult detail = minkowski_sum(p, q, o).take();
  std::vector<ConvexPiece> sums;
  for (const ConvexPiece& a : detail.pieces_p)
    for (const ConvexPiece& b : detail.pieces_q) sums.push_back(convex_sum(a, b));
  const std::string expected = write_json(union_of_convex(sums), nullptr, nullptr);
  const TightSet expected_tight = tight_set_of_convex(sums);

  std::atomic<int> mismatches{0};
  run_together([&](int t) {
    for (int round = 0; round < 2; ++round) {
      if (t % 2 == 0) {
        if (write_json(union_of_convex(sums), nullptr, nullptr) != expected) ++mismatches;
      } else if (!(tight_set_of_convex(sums) == expected_tight)) {
        ++mismatches;
      }
    }
  });
  EXPECT_EQ(mismatches.load(), 0);
}


// Boolean operations on shared exact sets (a sum's rational result among them) from four threads.
TEST(Concurrency, BooleansOnSharedSetsFromFourThreads) {
  const PolygonSet p = load("random_part2.dat"), q = load("knife_part2.dat");
  const RatPolygonSet a = minkowski_sum(p, q, options(DecompositionMethod::AngleBisector, UnionMethod::DivideConquer,
                                                      false)).take().polygons;
  const RatPolygonSet b = translated(a, RatPoint(mpq_class(7, 3), mpq_class(-5, 2)));
  std::vector<std::string> expected;
  for (BooleanOp op : kAllBooleanOps) expected.push_back(write_json(boolean_operation(a, b, op).polygons));
  std::atomic<int> mismatches{0};
  run_together([&](int t) {
    for (std::size_t k = 0; k < std::size(kAllBooleanOps); ++k) {
      const std::size_t i = (k + static_cast<std::size_t>(t)) % std::size(kAllBooleanOps);
      if (write_json(boolean_operation(a, b, kAllBooleanOps[i]).polygons) != expected[i]) ++mismatches;
    }
  });
  EXPECT_EQ(mismatches.load(), 0);
}

}  // namespace
}  // namespace msum
