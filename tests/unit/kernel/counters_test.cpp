// SPDX-License-Identifier: Apache-2.0
// Unit tests of KernelCounters and CounterScope: per-thread contexts, nesting, no counting outside.
#include <gtest/gtest.h>

#include <thread>

#include "msum/kernel.hpp"

namespace msum {
namespace {

void one_orientation() { orientation(RatPoint(Point{0, 0}), RatPoint(Point{1, 0}), RatPoint(Point{0, 1})); }

TEST(CounterScope, CountsOnlyInsideTheScope) {
  KernelCounters c;
  one_orientation();
  {
    const CounterScope scope(&c);
    EXPECT_EQ(active_counters(), &c);
    one_orientation();
    one_orientation();
  }
  one_orientation();
  EXPECT_EQ(c.filtered, 2u);
  EXPECT_EQ(c.exact, 0u);
  EXPECT_EQ(active_counters(), nullptr);
}

TEST(CounterScope, InnerScopeAddsItsWorkToTheOuterOne) {
  KernelCounters outer, inner;
  inner.filtered = 10;  // counts from before the scope are not passed on
  {
    const CounterScope a(&outer);
    one_orientation();
    {
      const CounterScope b(&inner);
      one_orientation();
      line_intersection(RatPoint(Point{0, 0}), RatPoint(Point{2, 2}), RatPoint(Point{0, 2}), RatPoint(Point{2, 0}));
      EXPECT_EQ(outer.filtered, 1u) << "the outer context is passed on only when the inner scope ends";
    }
    EXPECT_EQ(active_counters(), &outer);
  }
  EXPECT_EQ(inner.filtered, 11u);
  EXPECT_EQ(inner.constructions, 1u);
  EXPECT_EQ(outer.filtered, 2u);
  EXPECT_EQ(outer.constructions, 1u);
}

TEST(CounterScope, SameContextNestedIsNotCountedTwice) {
  KernelCounters c;
  {
    const CounterScope a(&c);
    const CounterScope b(&c);
    one_orientation();
  }
  EXPECT_EQ(c.filtered, 1u);
}

TEST(CounterScope, NullScopeSuspendsCounting) {
  KernelCounters c;
  const CounterScope a(&c);
  {
    const CounterScope off(nullptr);
    one_orientation();
  }
  EXPECT_EQ(c.filtered, 0u);
}

TEST(CounterScope, ContextIsPerThread) {
  KernelCounters mine, theirs;
  const CounterScope scope(&mine);
  std::thread other([&] {
    EXPECT_EQ(active_counters(), nullptr) << "a new thread starts without a context";
    const CounterScope s(&theirs);
    for (int i = 0; i < 5; ++i) one_orientation();
  });
  one_orientation();
  other.join();
  EXPECT_EQ(mine.filtered, 1u);
  EXPECT_EQ(theirs.filtered, 5u);
}

}  // namespace
}  // namespace msum
