// SPDX-License-Identifier: Apache-2.0
// Budgets (msum/budget.hpp): limits that are certain to trip raise LimitExceeded with the limit and
// the stage; generous ones change nothing; a budget belongs to its thread; deep nesting is no crash.
//
// No test depends on how fast the machine is: a timeout of zero is over at the first check point,
// a memory probe keyed on the stage trips exactly in that stage, and the tests that use a real
// clock (1 ms) run on an input whose sum takes seconds.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "msum/boolean.hpp"
#include "msum/budget.hpp"
#include "msum/io.hpp"
#include "msum/sum.hpp"
#include "support/generators.hpp"

namespace msum {
namespace {

using namespace std::chrono_literals;

// A seeded pair whose sum takes long enough (thousands of convex sums) for a 1 ms limit to trip
// in the middle of the work on any machine.
struct BigPair {
  gen::Case p = gen::make_case(gen::Family::Star, 120, 11);
  gen::Case q = gen::make_case(gen::Family::Star, 100, 12);
  PolygonSet ps = gen::to_polygon_set(p.rings), qs = gen::to_polygon_set(q.rings);
};

const BigPair& big() {
  static const BigPair pair;
  return pair;
}

PolygonSet small_square(Coord x0, Coord s) {
  return gen::to_polygon_set({{{x0, 0}, {x0 + s, 0}, {x0 + s, s}, {x0, s}}});
}

// Runs `f`, which must throw LimitExceeded, and returns it.
template <class F>
LimitExceeded expect_limit(F&& f) {
  try {
    f();
  } catch (const LimitExceeded& e) {
    return e;
  }
  ADD_FAILURE() << "no LimitExceeded";
  return LimitExceeded(LimitKind::Time, "", Error{});
}

RatPolygonSet to_rat_set(const PolygonSet& set) {
  RatPolygonSet out;
  for (const PolygonWithHoles& p : set.polygons()) out.push_back(to_rat(p));
  return out;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(Budget, WithoutLimitsNeverTrips) {
  Budget budget;
  EXPECT_NO_THROW(budget.check());
  EXPECT_GE(budget.elapsed_seconds(), 0.0);
  EXPECT_EQ(budget.where(), "");
}

TEST(Budget, ZeroTimeoutTripsAtTheFirstStageOfTheSum) {
  Limits limits;
  limits.timeout = 0ns;
  Budget budget(limits);
  SumOptions options;
  options.budget = &budget;
  const LimitExceeded e = expect_limit([&] { (void)minkowski_sum(big().ps, big().qs, options); });
  EXPECT_EQ(e.kind(), LimitKind::Time);
  EXPECT_EQ(e.error().code, ErrorCode::ResourceLimit);
  EXPECT_EQ(e.stage(), "computing P + Q");
  EXPECT_TRUE(starts_with(e.what(), "time limit of 0 s reached (")) << e.what();
  EXPECT_NE(std::string(e.what()).find(" while computing P + Q"), std::string::npos) << e.what();
  EXPECT_EQ(budget.where(), "") << "every Stage closed while unwinding";
  EXPECT_EQ(active_budget(), nullptr) << "the call's BudgetScope ended";
}

TEST(Budget, ShortTimeoutStopsABigSumInsideAStage) {
  // The inputs first: built inside the timed call, they used up a 1 ms limit before the sum's
  // first inner stage started (under ASan on a loaded machine). 20 ms leaves room for the
  // thread being descheduled before that stage; the sum takes seconds.
  const BigPair& in = big();
  Limits limits;
  limits.timeout = 20ms;
  Budget budget(limits);
  SumOptions options;
  options.method = SumMethod::Decomposition;
  options.budget = &budget;
  options.union_method = UnionMethod::Arrangement;  // seconds of work on this pair
  const LimitExceeded e = expect_limit([&] { (void)minkowski_sum(in.ps, in.qs, options); });
  EXPECT_EQ(e.kind(), LimitKind::Time);
  // Inside one of the pipeline's stages, whichever the clock reached.
  EXPECT_TRUE(starts_with(e.stage(), "computing P + Q: ")) << e.stage();
  EXPECT_TRUE(starts_with(e.what(), "time limit of 0.02 s reached (")) << e.what();
}

TEST(Budget, TinyMemoryLimitTripsWithTheProcessFigure) {
  Limits limits;
  limits.max_memory_bytes = 1;  // any process has more than one resident byte
  Budget budget(limits);
  SumOptions options;
  options.budget = &budget;
  const LimitExceeded e = expect_limit([&] { (void)minkowski_sum(big().ps, big().qs, options); });
  EXPECT_EQ(e.kind(), LimitKind::Memory);
  EXPECT_EQ(e.error().code, ErrorCode::ResourceLimit);
  EXPECT_EQ(e.stage(), "computing P + Q");
  EXPECT_TRUE(starts_with(e.what(), "memory limit of ")) << e.what();
  EXPECT_NE(std::string(e.what()).find(" MB in use) while computing P + Q"), std::string::npos) << e.what();
  EXPECT_GT(budget.memory_seen(), 1u);
  EXPECT_GT(process_resident_bytes(), 0u);
}

// A probe that reports 1 GB once the union has started merging (a progress note "merge k" is set
// only inside the merge loop), 0 before: the limit must trip at a check point of that loop.
std::size_t gigabyte_while_merging() {
  const Budget* b = active_budget();
  return b && b->where().find("(merge ") != std::string::npos ? std::size_t{1} << 30 : 0;
}

TEST(Budget, MemoryIsProbedInsideTheUnionLoop) {
  Limits limits;
  limits.max_memory_bytes = std::size_t{1} << 20;
  limits.memory_probe = &gigabyte_while_merging;
  Budget budget(limits);
  SumOptions options;
  options.method = SumMethod::Decomposition;
  options.budget = &budget;
  const LimitExceeded e = expect_limit([&] { (void)minkowski_sum(big().ps, big().qs, options); });
  EXPECT_EQ(e.kind(), LimitKind::Memory);
  EXPECT_TRUE(starts_with(e.stage(), "computing P + Q: taking the union (divide-conquer): merging boundaries (merge "))
      << e.stage();
  EXPECT_NE(std::string(e.what()).find("memory limit of 1 MB reached (1024 MB in use)"), std::string::npos) << e.what();
}

TEST(Budget, GenerousLimitsChangeNothing) {
  const gen::Case p = gen::make_case(gen::Family::Comb, 30, 3), q = gen::make_case(gen::Family::Star, 20, 4);
  const PolygonSet ps = gen::to_polygon_set(p.rings), qs = gen::to_polygon_set(q.rings);
  const SumResult free = minkowski_sum(ps, qs).take();
  Limits limits;
  limits.timeout = 3600s;
  limits.max_memory_bytes = std::size_t{1} << 40;
  Budget budget(limits);
  SumOptions options;
  options.budget = &budget;
  const SumResult limited = minkowski_sum(ps, qs, options).take();
  EXPECT_EQ(write_dat(limited.polygons), write_dat(free.polygons)) << p.describe() << " + " << q.describe();
  EXPECT_GT(budget.memory_seen(), 0u) << "the probe ran (at least at the stages)";
}

TEST(Budget, BooleanAndDecomposeTakeABudgetToo) {
  Limits limits;
  limits.timeout = 0ns;
  Budget budget(limits);
  const RatPolygonSet a = to_rat_set(big().ps), b = to_rat_set(big().qs);
  BooleanOptions boolean_options;
  boolean_options.budget = &budget;
  const LimitExceeded be = expect_limit([&] { (void)boolean_operation(a, b, BooleanOp::Intersection, boolean_options); });
  EXPECT_EQ(be.stage(), "computing A intersection B");

  DecompositionOptions decompose_options;
  decompose_options.method = DecompositionMethod::MinConvex;
  decompose_options.budget = &budget;
  const LimitExceeded de = expect_limit([&] { (void)decompose(big().ps, decompose_options); });
  EXPECT_EQ(de.stage(), "min-convex decomposition");
}

TEST(Budget, StagesNestAndReportProgress) {
  Budget budget;
  const BudgetScope scope(&budget);
  EXPECT_EQ(active_budget(), &budget);
  {
    Stage outer("outer");
    Stage inner("inner", "pair");
    inner.at(3, 400);
    EXPECT_EQ(budget.where(), "outer: inner (pair 3 of 400)");
    inner.at(4, 0);
    EXPECT_EQ(budget.where(), "outer: inner (pair 4)");
  }
  EXPECT_EQ(budget.where(), "");
  {
    const BudgetScope none(nullptr);  // null keeps the active budget
    EXPECT_EQ(active_budget(), &budget);
  }
}

TEST(Budget, ProgressIsReportedFromInsideTheWork) {
  // With no delay, every check point may report; the reports name the stages and the fraction
  // done, and the sum's result does not change.
  std::vector<std::string> places;
  std::vector<double> fractions;
  Limits limits;
  limits.progress_after = 0ms;
  limits.progress_every = 0ms;
  limits.progress = [&](const Budget& b) {
    places.push_back(b.where());
    fractions.push_back(b.fraction());
  };
  Budget budget(limits);
  SumOptions options;
  options.method = SumMethod::Decomposition;
  options.budget = &budget;
  const SumResult reported = minkowski_sum(big().ps, big().qs, options).take();
  options.budget = nullptr;
  const SumResult plain = minkowski_sum(big().ps, big().qs, options).take();
  EXPECT_EQ(write_dat(reported.polygons), write_dat(plain.polygons));
  ASSERT_GT(places.size(), 10u);
  bool saw_pairs = false;
  for (std::size_t i = 0; i < places.size(); ++i) {
    EXPECT_TRUE(starts_with(places[i], "computing P + Q")) << places[i];
    EXPECT_TRUE(fractions[i] == -1 || (fractions[i] >= 0 && fractions[i] <= 1)) << fractions[i];
    if (places[i].find("summing convex pairs (pair ") != std::string::npos && fractions[i] > 0) saw_pairs = true;
  }
  EXPECT_TRUE(saw_pairs) << "a stage with a known total reports its fraction";
}

TEST(Budget, ProgressWaitsForItsDelay) {
  int calls = 0;
  Limits limits;
  limits.progress_after = 3600s;
  limits.progress = [&](const Budget&) { ++calls; };
  Budget budget(limits);
  SumOptions options;
  options.budget = &budget;
  (void)minkowski_sum(big().ps, big().qs, options).take();
  EXPECT_EQ(calls, 0);
}

TEST(Budget, UnwindingRemembersWhereTheWorkWas) {
  Budget budget;
  const BudgetScope scope(&budget);
  try {
    Stage outer("reading a.dat");
    Stage inner("tokens", "token");
    inner.at(7, 9);
    throw std::bad_alloc();
  } catch (const std::bad_alloc&) {
  }
  EXPECT_EQ(budget.unwound_at(), "reading a.dat: tokens (token 7 of 9)");
}

// A budget belongs to its thread: a spent one on one thread leaves another thread's work alone.
TEST(Budget, OtherThreadsAreNotLimited) {
  const PolygonSet p = small_square(0, 10), q = small_square(0, 5);
  Limits limits;
  limits.timeout = 0ns;
  Budget spent(limits);
  const BudgetScope scope(&spent);
  std::string other_thread;
  std::thread t([&] { other_thread = write_dat(minkowski_sum(p, q).take().polygons); });
  t.join();
  EXPECT_EQ(other_thread, "1\n4\n0 0\n15 0\n15 15\n0 15\n0\n");
  EXPECT_THROW((void)minkowski_sum(p, q), LimitExceeded) << "this thread's active budget applies";
}

// polygon-in-hole-in-polygon, 300 levels deep: square annuli nested in each other. Nothing in the
// sum or the Boolean operations recurses on the nesting, and the gaps between annuli (2 units)
// are wider than the 1-unit square, so all 300 annuli survive.
TEST(DeepNesting, NestedAnnuliSumAndUnite) {
  constexpr int kLevels = 300;
  std::vector<PolygonWithHoles> annuli;
  for (int k = 0; k < kLevels; ++k) {
    const Coord outer = 8 * (k + 1), inner = outer - 4;  // ring k spans radii [8k + 4, 8k + 8]
    Ring o{{-outer, -outer}, {outer, -outer}, {outer, outer}, {-outer, outer}};
    Ring h{{-inner, -inner}, {-inner, inner}, {inner, inner}, {inner, -inner}};
    annuli.push_back(PolygonWithHoles::from_rings({o, h}).take());
  }
  const PolygonSet nested(annuli);
  const SumResult r = minkowski_sum(nested, small_square(0, 1)).take();
  EXPECT_EQ(r.polygons.size(), static_cast<std::size_t>(kLevels));
  const RatPolygonSet rat = to_rat_set(nested);
  const BooleanResult u = boolean_operation(rat, rat, BooleanOp::Union);
  EXPECT_EQ(u.polygons.size(), static_cast<std::size_t>(kLevels));
}

}  // namespace
}  // namespace msum
