// SPDX-License-Identifier: Apache-2.0
// Motion planning in the closed free space: every path checked by an independent swept-robot test,
// the scenes' known answers, exact-fit gate families, free-space membership against the checker,
// shortest paths taut and no longer than greedy ones, and scene errors.
#include <gtest/gtest.h>

#include <random>

#include "msum/apps.hpp"
#include "msum/io.hpp"
#include "msum/kernel_metrics.hpp"
#include "support/swept_collision.hpp"

namespace msum {
namespace {

std::string scene_path(const std::string& name) { return std::string(MSUM_TEST_DATA) + "/scenes/" + name; }

RatPoint pt(const mpq_class& x, const mpq_class& y) { return RatPoint(x, y); }

RatPolygonWithHoles rect(const mpq_class& x0, const mpq_class& y0, const mpq_class& x1, const mpq_class& y1) {
  return {{pt(x0, y0), pt(x1, y0), pt(x1, y1), pt(x0, y1)}, {}};
}

std::string describe(const std::vector<RatPoint>& path) {
  std::string s;
  for (const RatPoint& p : path) s += p.to_string() + "; ";
  return s;
}

// Exact sign of the length of path a minus that of path b.
Sign compare_lengths(const PlanResult& a, const PlanResult& b) {
  std::vector<RationalRootTerm> terms = a.length_terms;
  for (const RationalRootTerm& t : b.length_terms) terms.push_back({-t.coef, t.radicand});
  return sign_of_root_sum(terms);
}

// The path starts and ends where asked and the robot swept along every segment overlaps no
// obstacle's interior; a shortest path is also taut: no interior vertex can be cut off, unless it
// is a straight one.
void expect_valid_path(const Scene& scene, const PlanResult& r, bool shortest, const std::string& what) {
  ASSERT_TRUE(r.reachable) << what;
  ASSERT_FALSE(r.path.empty()) << what;
  EXPECT_EQ(r.path.front(), scene.start) << what;
  EXPECT_EQ(r.path.back(), scene.goal) << what;
  ASSERT_EQ(r.length_terms.size(), r.path.size() - 1) << what;
  const test::SweptCollision checker(scene.robot, scene.obstacles);
  for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
    EXPECT_FALSE(checker.overlaps(r.path[i], r.path[i + 1]))
        << what << ": segment " << i << " of " << describe(r.path) << " sweeps the robot into an obstacle";
  }
  if (!shortest) return;
  for (std::size_t i = 1; i + 1 < r.path.size(); ++i) {
    if (orientation(r.path[i - 1], r.path[i], r.path[i + 1]) == Sign::Zero) continue;
    EXPECT_TRUE(checker.overlaps(r.path[i - 1], r.path[i + 1]))
        << what << ": the shortest path " << describe(r.path) << " could skip vertex " << i;
  }
}

PlanResult plan(const Scene& scene, bool shortest) {
  PlanOptions options;
  options.shortest = shortest;
  auto r = plan_path(scene, options);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().describe());
  return r.ok() ? std::move(r).value() : PlanResult{};
}

Scene read_scene(const std::string& name) {
  auto s = parse_scene_file(scene_path(name));
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().describe());
  return s.ok() ? std::move(s).value() : Scene{};
}

TEST(PlanScenes, KnownAnswers) {
  struct Case {
    const char* file;
    bool reachable;
  };
  for (const Case& c : {Case{"gate_exact_fit.json", true}, Case{"gate_too_narrow.json", false},
                        Case{"gate_wide.json", true}, Case{"pocket_exact_goal.json", true}}) {
    const Scene scene = read_scene(c.file);
    for (bool shortest : {false, true}) {
      const PlanResult r = plan(scene, shortest);
      const std::string what = std::string(c.file) + (shortest ? " --shortest" : "");
      EXPECT_EQ(r.reachable, c.reachable) << what;
      if (!c.reachable) {
        // The start's component is enclosed and holds the start but not the goal.
        EXPECT_FALSE(r.start_component.empty()) << what;
        continue;
      }
      expect_valid_path(scene, r, shortest, what);
    }
  }
}

TEST(PlanScenes, ExactGateIsCrossedAlongItsZeroWidthPassage) {
  const Scene scene = read_scene("gate_exact_fit.json");
  for (bool shortest : {false, true}) {
    const PlanResult r = plan(scene, shortest);
    ASSERT_TRUE(r.reachable);
    // The gate's blocks span x in [-1, 1]; the robot (x in [z, z + 2]) is inside the gate for z in
    // (-3, 1), where only y = 0 is free: some segment runs along y = 0 over all of it.
    bool crossed = false;
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i) {
      const RatPoint &a = r.path[i], &b = r.path[i + 1];
      crossed |= a.y() == 0 && b.y() == 0 && std::min(a.x(), b.x()) <= -3 && std::max(a.x(), b.x()) >= 1;
    }
    EXPECT_TRUE(crossed) << describe(r.path);
    EXPECT_FALSE(r.space.tight.segments.empty());
  }
}

TEST(PlanScenes, ShortestLengthsAreExact) {
  // gate_wide: around the gate's corners (-3, 1) and (1, 1): 2 sqrt(41) + 4.
  const PlanResult r = plan(read_scene("gate_wide.json"), true);
  ASSERT_TRUE(r.reachable);
  std::vector<RationalRootTerm> terms = r.length_terms;
  terms.push_back(root_term(41, -2));
  terms.push_back(root_term(16, -1));
  EXPECT_EQ(sign_of_root_sum(terms), Sign::Zero) << describe(r.path);
  // pocket_exact_goal: straight down the zero-width passage into the pocket.
  const PlanResult pocket = plan(read_scene("pocket_exact_goal.json"), true);
  ASSERT_TRUE(pocket.reachable);
  EXPECT_EQ(pocket.path.size(), 2u) << describe(pocket.path);
}

// A wall across x = 0 with a gate of height `gap` (the robot is w x h, reference point at its
// lower-left corner): passable exactly when gap >= h, along a zero-width passage when gap == h.
Scene gate_scene(const mpq_class& w, const mpq_class& h, const mpq_class& gap) {
  Scene s;
  s.robot = {rect(0, 0, w, h)};
  const mpq_class top = 10, wall = 1;
  s.obstacles = {rect(-20, -1, 20, 0),        rect(-20, top, 20, top + 1), rect(-21, -1, -20, top + 1),
                 rect(20, -1, 21, top + 1), rect(0, 0, wall, 3),        rect(0, 3 + gap, wall, top)};
  s.start = pt(-10, 1);
  s.goal = pt(10, mpq_class(3, 2));
  return s;
}

TEST(PlanGates, ExactFitPassesNarrowerDoesNot) {
  std::mt19937_64 rng(20261222);
  for (int trial = 0; trial < 12; ++trial) {
    mpq_class w(static_cast<long>(1 + rng() % 5), static_cast<long>(1 + rng() % 3));
    mpq_class h(static_cast<long>(1 + rng() % 9), static_cast<long>(2 + rng() % 4));
    mpq_class eps(1, static_cast<long>(7 + rng() % 1000));
    w.canonicalize();
    h.canonicalize();
    SCOPED_TRACE("seed 20261222, trial " + std::to_string(trial) + ": robot " + w.get_str() + " x " + h.get_str());
    const Scene exact = gate_scene(w, h, h), narrow = gate_scene(w, h, h - eps), wide = gate_scene(w, h, h + eps);
    for (bool shortest : {false, true}) {
      const PlanResult r = plan(exact, shortest);
      expect_valid_path(exact, r, shortest, "exact gate");
      bool along = false;  // the passage: y = 3 while the robot is in the wall
      for (std::size_t i = 0; i + 1 < r.path.size(); ++i) along |= r.path[i].y() == 3 && r.path[i + 1].y() == 3;
      EXPECT_TRUE(along) << describe(r.path);
      EXPECT_FALSE(plan(narrow, shortest).reachable);
      expect_valid_path(wide, plan(wide, shortest), shortest, "wide gate");
    }
  }
}

// Random scenes on a small integer grid, so that exact fits and zero-width passages are common,
// inside walls around [-2, 20]^2, so that some goals are enclosed.
Scene random_scene(std::mt19937_64& rng) {
  Scene s;
  s.obstacles = {rect(-3, -3, 21, -2), rect(-3, 20, 21, 21), rect(-3, -2, -2, 20), rect(20, -2, 21, 20)};
  const std::vector<RatRing> robots = {
      {pt(0, 0), pt(2, 0), pt(2, 2), pt(0, 2)},
      {pt(0, 0), pt(2, 0), pt(0, 1)},
      {pt(0, 0), pt(2, 0), pt(2, 1), pt(1, 1), pt(1, 2), pt(0, 2)},  // an L
      {pt(-1, -1), pt(1, -1), pt(1, 1), pt(-1, 1)},
  };
  s.robot = {{robots[rng() % robots.size()], {}}};
  const int count = 4 + static_cast<int>(rng() % 12);
  for (int k = 0; k < count; ++k) {
    const long x = static_cast<long>(rng() % 16), y = static_cast<long>(rng() % 16);
    if (rng() % 3 == 0) {  // a triangle
      const long a = 1 + static_cast<long>(rng() % 4), b = 1 + static_cast<long>(rng() % 4);
      s.obstacles.push_back({{pt(x, y), pt(x + a, y), pt(x, y + b)}, {}});
    } else {
      s.obstacles.push_back(rect(x, y, x + 1 + static_cast<long>(rng() % 5), y + 1 + static_cast<long>(rng() % 5)));
    }
  }
  return s;
}

// A half-integer placement in [-2, 20]^2.
RatPoint random_placement(std::mt19937_64& rng) {
  mpq_class xy[2];
  for (mpq_class& c : xy) {
    c = mpq_class(static_cast<long>(rng() % 45) - 4, 2);
    c.canonicalize();
  }
  return pt(xy[0], xy[1]);
}

TEST(PlanRandom, PathsPassTheSweptCheckerAndShortestIsShorter) {
  std::mt19937_64 rng(7);
  int reachable = 0, unreachable = 0;
  std::size_t reduced_tests = 0, full_tests = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Scene s = random_scene(rng);
    s.goal = random_placement(rng);
    if (trial % 2 == 0) {
      // A room around the goal whose door (on its left) is closed, or 1, 2 or 3 high.
      const mpq_class gx = s.goal.x(), gy = s.goal.y(), a = static_cast<long>(rng() % 3);
      const long door = static_cast<long>(rng() % 4);
      for (const RatPolygonWithHoles& wall :
           {rect(gx - 4, gy - 4, gx + 4, gy - 3), rect(gx - 4, gy + 3, gx + 4, gy + 4), rect(gx + 3, gy - 3, gx + 4, gy + 3),
            rect(gx - 4, gy - 3, gx - 3, gy - 3 + a + (door == 0 ? 6 : 0)), rect(gx - 4, gy - 3 + a + door, gx - 3, gy + 3)}) {
        if (wall.outer[0].y() < wall.outer[2].y()) s.obstacles.push_back(wall);
      }
    }
    const test::SweptCollision checker(s.robot, s.obstacles);
    if (checker.overlaps(s.goal)) continue;
    do s.start = random_placement(rng); while (checker.overlaps(s.start));
    SCOPED_TRACE("seed 7, trial " + std::to_string(trial));
    const PlanResult greedy = plan(s, false), shortest = plan(s, true);
    ASSERT_EQ(greedy.reachable, shortest.reachable);
    if (!greedy.reachable) {
      ++unreachable;
      // The start's component, when bounded, holds the start and not the goal.
      if (!greedy.start_component.empty()) {
        auto inside = [&](const RatPoint& z) {
          for (const RatPolygonWithHoles& p : greedy.start_component) {
            if (locate(p.outer, z) == Location::Outside) continue;
            bool in_hole = false;
            for (const RatRing& h : p.holes) in_hole |= locate(h, z) == Location::Inside;
            if (!in_hole) return true;
          }
          return false;
        };
        EXPECT_TRUE(inside(s.start)) << s.start.to_string();
        EXPECT_FALSE(inside(s.goal)) << s.goal.to_string();
      }
      continue;
    }
    ++reachable;
    expect_valid_path(s, greedy, false, "greedy");
    expect_valid_path(s, shortest, true, "shortest");
    EXPECT_NE(compare_lengths(shortest, greedy), Sign::Positive);
    // The reduced visibility graph (tangent corners only) keeps a shortest path: the same exact
    // length as the full graph's, with fewer visibility tests.
    PlanOptions full;
    full.shortest = true;
    full.reduced_graph = false;
    auto all = plan_path(s, full);
    ASSERT_TRUE(all.ok());
    EXPECT_EQ(compare_lengths(shortest, all.value()), Sign::Zero);
    EXPECT_LE(shortest.stats.visibility_tests, all.value().stats.visibility_tests);
    reduced_tests += shortest.stats.visibility_tests;
    full_tests += all.value().stats.visibility_tests;
  }
  // The family exercises both answers, and the reduced graph prunes.
  EXPECT_GT(reachable, 10);
  EXPECT_GT(unreachable, 2);
  EXPECT_LT(reduced_tests, full_tests);
}

TEST(FreeSpace, MembershipAgreesWithTheSweptChecker) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 25; ++trial) {
    const Scene s = random_scene(rng);
    auto space = configuration_space(s.obstacles, s.robot);
    ASSERT_TRUE(space.ok());
    const FreeSpace free(space.value());
    const test::SweptCollision checker(s.robot, s.obstacles);
    std::vector<RatPoint> samples = free.map().vertices();
    for (const auto& [a, b] : space.value().tight.segments) samples.push_back(midpoint(a, b));
    for (const RatPoint& p : space.value().tight.points) samples.push_back(p);
    const auto& half = free.map().halfedges();
    for (std::size_t e = 0; e < free.map().edge_count(); ++e) {
      samples.push_back(midpoint(free.map().vertices()[half[2 * e].origin], free.map().vertices()[half[2 * e + 1].origin]));
    }
    for (int k = 0; k < 200; ++k) samples.push_back(random_placement(rng));
    for (const RatPoint& z : samples) {
      EXPECT_EQ(free.contains(z), !checker.overlaps(z)) << "seed 11, trial " << trial << ", placement " << z.to_string();
    }
    // Segments between random free samples: free exactly when the swept robot overlaps nothing.
    // Most samples are map vertices and edge midpoints, so segments pass through vertices, run
    // along edges and end inside them: every way segment_free decides a piece at its ends.
    for (int k = 0; k < 250; ++k) {
      const RatPoint &a = samples[rng() % samples.size()], &b = samples[rng() % samples.size()];
      EXPECT_EQ(free.segment_free(a, b), !checker.overlaps(a, b))
          << "seed 11, trial " << trial << ", segment " << a.to_string() << " - " << b.to_string();
    }
  }
}

TEST(PlanErrors, BlockedStartOrGoalNamesTheObstacle) {
  Scene s = read_scene("gate_exact_fit.json");
  s.start = pt(0, mpq_class(1, 2));  // overlaps the upper gate block, obstacle 5
  auto r = plan_path(s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::Blocked);
  EXPECT_NE(r.error().message.find("start (0, 1/2)"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("obstacle 5"), std::string::npos) << r.error().message;
  s = read_scene("gate_exact_fit.json");
  s.goal = pt(mpq_class(-21, 2), 0);  // inside the left wall, obstacle 3
  r = plan_path(s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("goal (-21/2, 0)"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("obstacle 3"), std::string::npos) << r.error().message;
}

TEST(PlanErrors, StartEqualsGoalAndNoObstacles) {
  Scene s = read_scene("gate_wide.json");
  s.goal = s.start;
  const PlanResult same = plan(s, true);
  ASSERT_TRUE(same.reachable);
  EXPECT_EQ(same.path, std::vector<RatPoint>{s.start});
  s.obstacles.clear();
  s.goal = pt(100, -3);
  const PlanResult open = plan(s, false);
  ASSERT_TRUE(open.reachable);
  EXPECT_EQ(open.path, (std::vector<RatPoint>{s.start, s.goal}));
}

TEST(SceneReader, Errors) {
  const std::string robot = R"({"__class__": "RobotPolygon", "poly": [[0, 0], [1, 0], [1, 1]], "start": [5, 5], "end": [6, 6]})";
  auto read = [](const std::string& text) { return parse_scene_text(text, "s.json"); };
  auto several = read(R"({"obstacles": [], "robots": [)" + robot + "," + robot + "]}");
  ASSERT_FALSE(several.ok());
  EXPECT_EQ(several.error().code, ErrorCode::Unsupported);
  EXPECT_NE(several.error().message.find("2 robots"), std::string::npos);
  auto disc = read(R"({"obstacles": [{"__class__": "ObstacleDisc", "location": [0, 0], "radius": 1}], "robots": [)" + robot + "]}");
  ASSERT_FALSE(disc.ok());
  EXPECT_EQ(disc.error().code, ErrorCode::Unsupported);
  EXPECT_EQ(disc.error().polygon, 0);
  EXPECT_NE(disc.error().message.find("ObstacleDisc"), std::string::npos);
  auto rod = read(R"({"obstacles": [], "robots": [{"__class__": "RobotRod", "length": 1}]})");
  ASSERT_FALSE(rod.ok());
  EXPECT_EQ(rod.error().code, ErrorCode::Unsupported);
  auto none = read(R"({"obstacles": [], "robots": []})");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().code, ErrorCode::Syntax);
  auto empty = read("{}");
  ASSERT_FALSE(empty.ok());
  auto bowtie = read(R"({"obstacles": [{"__class__": "ObstaclePolygon", "poly": [[9, 9], [10, 9], [10, 10], [11, 8]]},
                                      {"__class__": "ObstaclePolygon", "poly": [[0, 0], [2, 0], [0, 2], [2, 2]]}], "robots": [)" +
                     robot + "]}");
  ASSERT_FALSE(bowtie.ok());
  EXPECT_EQ(bowtie.error().code, ErrorCode::SelfIntersection);
  EXPECT_EQ(bowtie.error().file, "s.json");
  EXPECT_NE(bowtie.error().message.find("obstacle "), std::string::npos) << bowtie.error().describe();
  auto decimals = read(R"({"obstacles": [], "robots": [{"poly": [[0.1, 0], [1, 0], [1, 0.3]], "start": [0.5, 2.25], "end": [1e1, 0]}]})");
  ASSERT_TRUE(decimals.ok()) << decimals.error().describe();
  EXPECT_EQ(decimals.value().robot[0].outer[0].x(), mpq_class(1, 10));
  EXPECT_EQ(decimals.value().start, pt(mpq_class(1, 2), mpq_class(9, 4)));
  EXPECT_EQ(decimals.value().goal, pt(10, 0));
  auto junk = read(R"({"robots": [{"poly": [[0, 0], [1, 0], [1, 1]], "start": [0, "x"], "end": [0, 0]}]})");
  ASSERT_FALSE(junk.ok());
  EXPECT_EQ(junk.error().code, ErrorCode::Syntax);
}

}  // namespace
}  // namespace msum
