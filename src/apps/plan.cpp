// SPDX-License-Identifier: Apache-2.0
// Translational motion planning in the closed free space: a lazy visibility-graph search (the
// paper's Fig. 4 application; contact allowed, so paths may run along zero-width passages).
//
// In a closed polygonal domain a shortest path is polygonal and turns only at vertices of the
// domain's boundary: here the vertices of the free-space map (forbidden-polygon corners, the ends
// and crossings of tight segments). So the visibility graph over those vertices, the start and
// the goal contains a shortest path, and any path when one exists. Edges are found lazily: a
// node's neighbours are tested (FreeSpace::passage_free) only when the search expands it.
// Without --shortest the search is greedy best-first by the straight-line distance to the goal;
// with it, A* with the same admissible, consistent heuristic, every comparison of path lengths
// (sums of square roots of rationals) exact: a certified double filter, then sign_of_root_sum.
#include <chrono>
#include <cmath>
#include <queue>

#include "kernel/budget_tick.hpp"
#include "msum/apps.hpp"
#include "msum/boolean.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A length sum_i sqrt(a_i) with a double approximation; `reliable` when every term's double is
// within 2^-51 relative of its value (squared length within the normal double range).
struct Length {
  std::vector<RationalRootTerm> terms;
  double approx = 0;
  bool reliable = true;
};

Length segment_length(const RatPoint& a, const RatPoint& b) {
  Length out;
  out.terms.push_back(length_term(a, b));
  const mpq_class dx = a.x() - b.x(), dy = a.y() - b.y();
  const double d2 = mpq_class(dx * dx + dy * dy).get_d();
  out.approx = std::sqrt(d2);
  out.reliable = std::isnormal(d2) && std::isfinite(d2);
  return out;
}

Length operator+(Length a, const Length& b) {
  a.terms.insert(a.terms.end(), b.terms.begin(), b.terms.end());
  a.approx += b.approx;
  a.reliable = a.reliable && b.reliable;
  return a;
}

// Exact sign of a - b. Each term's double is within 2^-51 relative, and k additions of positive
// values add at most k 2^-53 of the total: trust the doubles beyond (k + 8) 2^-49 (a + b).
Sign compare(const Length& a, const Length& b) {
  if (a.reliable && b.reliable) {
    const double k = static_cast<double>(a.terms.size() + b.terms.size() + 8);
    const double bound = k * 0x1p-49 * (a.approx + b.approx);
    const double d = a.approx - b.approx;
    if (d > bound) return Sign::Positive;
    if (d < -bound) return Sign::Negative;
  }
  std::vector<RationalRootTerm> terms = a.terms;
  for (const RationalRootTerm& t : b.terms) terms.push_back({-t.coef, t.radicand});
  return sign_of_root_sum(terms);
}

class Search {
 public:
  Search(const FreeSpace& free, std::vector<RatPoint> nodes, std::vector<std::optional<std::pair<RatPoint, RatPoint>>> corners,
         bool reduced, PlanStats& stats)
      : free_(free), nodes_(std::move(nodes)), corners_(std::move(corners)), reduced_(reduced), stats_(stats),
        parent_(nodes_.size(), kNoNode) {
    to_goal_.reserve(nodes_.size());
    for (const RatPoint& v : nodes_) to_goal_.push_back(segment_length(v, nodes_[kGoal]));
  }

  // Greedy best-first: expand the discovered node nearest the goal; discover every undiscovered
  // node it sees. Complete (every reachable node is discovered eventually).
  bool greedy() {
    std::vector<char> discovered(nodes_.size(), 0);
    auto farther = [&](std::uint32_t x, std::uint32_t y) { return compare(to_goal_[x], to_goal_[y]) == Sign::Positive; };
    std::priority_queue<std::uint32_t, std::vector<std::uint32_t>, decltype(farther)> open(farther);
    discovered[kStart] = 1;
    open.push(kStart);
    while (!open.empty()) {
      const std::uint32_t u = open.top();
      open.pop();
      if (u == kGoal) return true;
      ++stats_.expanded;
      // The goal first: seeing it ends the search.
      if (!discovered[kGoal] && visible(u, kGoal)) {
        parent_[kGoal] = u;
        return true;
      }
      for (std::uint32_t v = 0; v < nodes_.size(); ++v) {
        if (discovered[v] || v == kGoal || !visible(u, v)) continue;
        discovered[v] = 1;
        parent_[v] = u;
        open.push(v);
      }
    }
    return false;
  }

  // A*: g exact, f = g + |v - goal|; a closed node's g is final (the heuristic is consistent).
  bool shortest() {
    std::vector<std::optional<Length>> g(nodes_.size());
    std::vector<char> closed(nodes_.size(), 0);
    struct Entry {
      Length f;
      std::uint32_t node;
    };
    auto worse = [](const Entry& x, const Entry& y) { return compare(x.f, y.f) == Sign::Positive; };
    std::priority_queue<Entry, std::vector<Entry>, decltype(worse)> open(worse);
    g[kStart] = Length{};
    open.push({to_goal_[kStart], kStart});
    while (!open.empty()) {
      const std::uint32_t u = open.top().node;
      open.pop();
      if (closed[u]) continue;  // a stale entry
      closed[u] = 1;
      if (u == kGoal) return true;
      ++stats_.expanded;
      for (std::uint32_t v = 0; v < nodes_.size(); ++v) {
        if (closed[v] || !visible(u, v)) continue;
        Length through = *g[u] + segment_length(nodes_[u], nodes_[v]);
        if (g[v] && compare(through, *g[v]) != Sign::Negative) continue;
        parent_[v] = u;
        open.push({through + to_goal_[v], v});
        g[v] = std::move(through);
      }
    }
    return false;
  }

  std::vector<RatPoint> path() const {
    std::vector<RatPoint> out;
    for (std::uint32_t v = kGoal; v != kNoNode; v = parent_[v]) out.push_back(nodes_[v]);
    std::reverse(out.begin(), out.end());
    return out;
  }

  static constexpr std::uint32_t kStart = 0, kGoal = 1;

 private:
  static constexpr std::uint32_t kNoNode = UINT32_MAX;
  // u -> v can be an edge of a shortest path: v is the start or goal, not a plain corner, or a
  // corner with the line uv tangent there (neither neighbour strictly on each side); a path that
  // bends at a corner the line cuts through can be shortened there (the reduced visibility graph,
  // which holds a shortest path and so joins the start and the goal whenever the full one does).
  bool may_turn_at(std::uint32_t u, std::uint32_t v) const {
    if (!reduced_ || !corners_[v]) return true;
    const Sign p = orientation(nodes_[u], nodes_[v], corners_[v]->first);
    const Sign q = orientation(nodes_[u], nodes_[v], corners_[v]->second);
    return !((p == Sign::Positive && q == Sign::Negative) || (p == Sign::Negative && q == Sign::Positive));
  }

  bool visible(std::uint32_t u, std::uint32_t v) {
    if (!may_turn_at(u, v)) return false;
    detail::budget_tick();
    ++stats_.visibility_tests;
    return free_.passage_free(nodes_[u], nodes_[v]);  // every node is free
  }

  const FreeSpace& free_;
  std::vector<RatPoint> nodes_;
  std::vector<std::optional<std::pair<RatPoint, RatPoint>>> corners_;  // by node
  bool reduced_;
  PlanStats& stats_;
  std::vector<std::uint32_t> parent_;
  std::vector<Length> to_goal_;
};

Error blocked(const Scene& scene, const char* which, const RatPoint& z) {
  Error e;
  e.code = ErrorCode::Blocked;
  e.message = std::string("the robot at the ") + which + " (" + z.x().get_str() + ", " + z.y().get_str() + ")";
  if (const auto k = overlapped_obstacle(scene, z)) {
    e.message += " overlaps obstacle " + std::to_string(*k) + "'s interior";
  } else {
    e.message += " overlaps an obstacle's interior";  // not reached: some obstacle is overlapped
  }
  return e;
}

}  // namespace

std::optional<std::size_t> overlapped_obstacle(const Scene& scene, const RatPoint& z) {
  const RatPolygonSet robot = translated(scene.robot, z);
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    if (!boolean_operation(robot, {scene.obstacles[k]}, BooleanOp::Intersection).polygons.empty()) return k;
  }
  return std::nullopt;
}

Result<PlanResult> plan_path(const Scene& scene, const PlanOptions& options) {
  PlanResult out;
  auto t0 = std::chrono::steady_clock::now();
  auto space = configuration_space(scene.obstacles, scene.robot, options.sum);
  if (!space) return space.error();
  out.space = std::move(space.value());
  out.stats.ms_cspace = ms_since(t0);

  t0 = std::chrono::steady_clock::now();
  const FreeSpace free(out.space);
  const std::optional<std::uint32_t> from = free.component(scene.start), to = free.component(scene.goal);
  out.stats.ms_free_space = ms_since(t0);
  if (!from) return blocked(scene, "start", scene.start);
  if (!to) return blocked(scene, "goal", scene.goal);

  t0 = std::chrono::steady_clock::now();
  if (*from != *to) {
    out.start_component = free.component_region(*from);
    out.start_component_degenerate = free.component_degenerate(*from);
    out.start_component_unbounded = free.component_unbounded(*from);
    out.stats.ms_search = ms_since(t0);
    return out;
  }
  out.reachable = true;
  const Stage searching(options.shortest ? "searching for the shortest path" : "searching for a path");
  if (scene.start == scene.goal) {
    out.path = {scene.start};
    out.stats.ms_search = ms_since(t0);
    return out;
  }
  std::vector<RatPoint> nodes{scene.start, scene.goal};
  std::vector<std::optional<std::pair<RatPoint, RatPoint>>> corners(2);  // the start and the goal: none
  {
    std::vector<RatPoint> vertices = free.component_vertices(*from);
    auto vertex_corners = free.component_corners(*from);
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      if (vertices[i] == scene.start || vertices[i] == scene.goal) continue;
      nodes.push_back(std::move(vertices[i]));
      corners.push_back(std::move(vertex_corners[i]));
    }
  }
  out.stats.nodes = nodes.size();
  Search search(free, std::move(nodes), std::move(corners), options.reduced_graph, out.stats);
  const bool found = options.shortest ? search.shortest() : search.greedy();
  MSUM_CHECK(found);  // the start and the goal share a component, so the visibility graph joins them
  out.path = search.path();
  for (std::size_t i = 0; i + 1 < out.path.size(); ++i) {
    const Length piece = segment_length(out.path[i], out.path[i + 1]);
    out.length += piece.approx;
    out.length_terms.push_back(piece.terms[0]);
  }
  out.stats.ms_search = ms_since(t0);
  return out;
}

}  // namespace msum
