// SPDX-License-Identifier: Apache-2.0
// Points read from several threads at once: exact values and predicates agree, nothing is mutated.
//
// Run under ThreadSanitizer by scripts/test.sh (--gtest_filter='Concurrency*'); a point built
// lazily on first use (a cache behind const) is reported there as a data race.
#include <gtest/gtest.h>

#include <latch>
#include <string>
#include <thread>
#include <vector>

#include "msum/kernel.hpp"

namespace msum {
namespace {

constexpr int kThreads = 4;

// Small, big-integer, rational and homogeneous points, never read before the threads start.
std::vector<RatPoint> shared_points() {
  std::vector<RatPoint> v;
  for (Coord i = 0; i < 6; ++i) {
    v.emplace_back(Point{3 * i - 7, 5 - 2 * i});                                    // small
    v.emplace_back(Point{(Coord{1} << 40) + i, -(Coord{1} << 38) - 3 * i});        // big integers
    v.emplace_back(mpq_class(2 * i + 1, 3), mpq_class(-5, 2 * i + 7));             // rationals
    v.push_back(RatPoint::homogeneous(7 * i + 1, -11 * i + 4, 3 * i + 5));         // crossings
    v.push_back(line_intersection(RatPoint(Point{0, 0}), RatPoint(Point{7, 3 + i}),  // collinear
                                  RatPoint(Point{0, 5}), RatPoint(Point{4, -1 - i})));
  }
  return v;
}

// Every exact value and every predicate on triples, as text.
std::string evaluate(const std::vector<RatPoint>& v) {
  std::string out;
  for (const RatPoint& p : v) out += p.to_string() + (p.is_integer() ? " i;" : ";");
  for (std::size_t a = 0; a < v.size(); ++a) {
    for (std::size_t b = 0; b < v.size(); ++b) {
      out += std::to_string(static_cast<int>(compare_xy(v[a], v[b])));
      for (std::size_t c = 0; c < v.size(); c += 3) {
        out += std::to_string(static_cast<int>(orientation(v[a], v[b], v[c])));
        out += std::to_string(static_cast<int>(dot_sign(v[a], v[b], v[c])));
      }
    }
    out += (v[a] + v[(a + 1) % v.size()]).to_string();
  }
  return out;
}

TEST(ConcurrencyKernel, SharedPointsReadFromFourThreads) {
  const std::vector<RatPoint> reference = shared_points();
  const std::string expected = evaluate(reference);

  const std::vector<RatPoint> shared = shared_points();  // fresh: nothing computed yet
  std::vector<std::string> got(kThreads);
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      got[t] = evaluate(shared);
    });
  }
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(got[t], expected) << "thread " << t;
}

}  // namespace
}  // namespace msum
