// SPDX-License-Identifier: Apache-2.0
// The mixed objective of paper Section 5.2 and Appendix A.2-A.3: P and Q decomposed together.
//
// c(D_PQ) = k_Q (2 Delta_P + pi_P) + k_P (2 Delta_Q + pi_Q) is the total perimeter of the convex
// sums P_i + Q_j (Section 5.2): 2 Delta + pi is the summed perimeter of the pieces, k the number
// of pieces. Steps:
// (1) per vertex ring (make_vertex_rings; holes bridged, footnote 4): a0 = the piece count of a
//     minimum-length decomposition (A.1, fewest pieces among them), then the curve
//     chat(ring, a) for a <= a0 (A.2; more pieces than a0 never shorten, so a0 ends the curve;
//     a0 <= 2r + 1 since every diagonal of a minimum-length decomposition is essential);
// (2) per polygon set, the rings' curves combined by min-plus convolution over piece counts
//     (a convex component is one piece of length 0); pi is the sum of the ring perimeters, in
//     which a bridge counts twice (it is a side of two pieces), so 2 Delta + pi stays the summed
//     piece perimeter;
// (3) c* = min over the curves' points (a, chat_P(a)) x (b, chat_Q(b)) (Theorem A.3; a count
//     between two points has the length of the lower one and only a larger k, so it never wins).
// Every comparison is exact: RootSum for integer points, sign_of_root_sum when a fixed decomposition
// of Q has Steiner points. Complexity: step (1) is that of A.2 (O(m^2 r^4) in the worst case;
// with Pareto lists, usually far less), step (2) O(sum of curve sizes^2), step (3) O(a0_P a0_Q)
// exact comparisons.
// Holes: the result is optimal for the bridged rings, not for the polygon with holes. Rings of
// one polygon (holes touching its boundary can split it into several rings) and components of a
// set are combined exactly in decompose_mixed; mixed_self, used by decompose() one ring at a
// time, optimises each ring on its own.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>

#include "decompose/decompose_internal.hpp"
#include "decompose/finish.hpp"
#include "decompose/length_dp.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum {

namespace decompose_detail {

namespace {

RootSum ring_perimeter(const std::vector<Point>& points) {
  RootSum total;
  for (std::size_t k = 0; k < points.size(); ++k) total += RootSum::length(points[k], points[(k + 1) % points.size()]);
  return total;
}

// Steps (1): the trade-off curve of one ring.
std::vector<LengthPoint> ring_curve(const VertexRing& ring, const DiagonalTable& reflex_diagonals) {
  const LengthPoint shortest = min_length_point(ring, reflex_diagonals);
  return min_length_curve(ring, reflex_diagonals, shortest.pieces);
}

// One point of a set's curve: total pieces, exact total diagonal length, and the point taken
// on each ring's curve (rings numbered over all components).
struct SetPoint {
  std::size_t pieces = 0;
  RootSum length;
  std::vector<std::uint32_t> choice;
};

struct SetPlan {
  struct Component {
    bool convex = false;
    std::vector<VertexRing> rings;
    std::size_t first_ring = 0;  // index of rings[0] over the whole set
  };
  std::vector<Component> components;
  std::vector<std::vector<LengthPoint>> curves;  // per ring over the set
  RootSum perimeter;
  std::vector<SetPoint> curve;
};

// Pareto-minimal points: pieces strictly increasing, lengths strictly decreasing (exact).
std::vector<SetPoint> pareto(std::vector<SetPoint> points) {
  std::stable_sort(points.begin(), points.end(), [](const SetPoint& a, const SetPoint& b) { return a.pieces < b.pieces; });
  std::vector<SetPoint> out;
  for (std::size_t k = 0; k < points.size();) {
    std::size_t best = k, next = k + 1;
    for (; next < points.size() && points[next].pieces == points[k].pieces; ++next) {
      if (compare(points[next].length, points[best].length) == Sign::Negative) best = next;
    }
    if (out.empty() || compare(points[best].length, out.back().length) == Sign::Negative) {
      out.push_back(std::move(points[best]));
    }
    k = next;
  }
  return out;
}

std::vector<SetPoint> convolve(const std::vector<SetPoint>& acc, const std::vector<LengthPoint>& curve) {
  std::vector<SetPoint> sums;
  for (const SetPoint& a : acc) {
    for (std::uint32_t t = 0; t < curve.size(); ++t) {
      SetPoint s{a.pieces + curve[t].pieces, a.length + curve[t].length, a.choice};
      s.choice.push_back(t);
      sums.push_back(std::move(s));
    }
  }
  return pareto(std::move(sums));
}

SetPlan plan_set(const PolygonSet& set) {
  SetPlan plan;
  std::vector<SetPoint> acc{SetPoint{}};
  for (const PolygonWithHoles& polygon : set.polygons()) {
    SetPlan::Component component;
    component.first_ring = plan.curves.size();
    if (takes_convex_shortcut(polygon)) {
      component.convex = true;
      plan.perimeter += ring_perimeter(polygon.outer().vertices());
      plan.curves.push_back({LengthPoint{1, {}, 0, {}}});
    } else {
      component.rings = make_vertex_rings(polygon);
      for (const VertexRing& ring : component.rings) {
        plan.perimeter += ring_perimeter(ring.points);
        const DiagonalTable table(ring, true);
        plan.curves.push_back(ring_curve(ring, table));
      }
    }
    const std::size_t rings = component.convex ? 1 : component.rings.size();
    for (std::size_t r = 0; r < rings; ++r) acc = convolve(acc, plan.curves[component.first_ring + r]);
    plan.components.push_back(std::move(component));
  }
  plan.curve = std::move(acc);
  return plan;
}

// 2 Delta + pi: the summed perimeter of the pieces.
RootSum piece_perimeters(const SetPlan& plan, const SetPoint& point) { return 2 * point.length + plan.perimeter; }

// The Decomposition of the set for one point of its curve.
Decomposition build(const PolygonSet& set, const SetPlan& plan, const SetPoint& point) {
  Decomposition total;
  for (std::size_t c = 0; c < plan.components.size(); ++c) {
    const PolygonWithHoles& polygon = set.polygons()[c];
    const SetPlan::Component& component = plan.components[c];
    std::vector<RatRing> pieces;
    std::size_t chords = 0;
    if (component.convex) {
      pieces.push_back(convex_shortcut_piece(polygon));
    } else {
      for (std::size_t r = 0; r < component.rings.size(); ++r) {
        const std::size_t ring_index = component.first_ring + r;
        const std::vector<Diagonal>& diagonals = plan.curves[ring_index][point.choice[ring_index]].diagonals;
        std::vector<RatRing> ring_pieces = pieces_from_diagonals(component.rings[r], diagonals);
        pieces.insert(pieces.end(), std::make_move_iterator(ring_pieces.begin()),
                      std::make_move_iterator(ring_pieces.end()));
        chords += diagonals.size() + component.rings[r].bridges;
      }
    }
    add_component(total, finish_decomposition(polygon, std::move(pieces), chords));
  }
  return total;
}

double elapsed_ms(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The summed perimeter of given pieces: exact as a RootSum when every vertex is an integer
// point, otherwise as rational-coefficient terms.
struct FixedPerimeter {
  bool integral = true;
  RootSum small;
  std::vector<RationalRootTerm> big;
};

FixedPerimeter fixed_perimeter(const std::vector<ConvexPiece>& pieces) {
  FixedPerimeter out;
  for (const ConvexPiece& piece : pieces) {
    for (const RatPoint& p : piece) out.integral = out.integral && p.is_integer();
  }
  for (const ConvexPiece& piece : pieces) {
    for (std::size_t k = 0; k < piece.size(); ++k) {
      const RatPoint& a = piece[k];
      const RatPoint& b = piece[(k + 1) % piece.size()];
      if (out.integral) {
        out.small += RootSum::length(a.to_point(), b.to_point());
      } else {
        out.big.push_back(length_term(a, b));
      }
    }
  }
  return out;
}

Error unsupported(std::string message) {
  Error e;
  e.code = ErrorCode::Unsupported;
  e.message = std::move(message);
  return e;
}

}  // namespace

// The decomposition of one ring P minimising c for P + P with both operands decomposed the same
// way: c = 2 a (2 chat(P, a) + pi_P) over the points of the curve. (Among the a, only the curve's
// points can win: between two of them c is a concave quadratic in a.)
std::vector<Diagonal> mixed_self(const VertexRing& ring, const DiagonalTable& reflex_diagonals) {
  const std::vector<LengthPoint> curve = ring_curve(ring, reflex_diagonals);
  const RootSum perimeter = ring_perimeter(ring.points);
  std::size_t best = 0;
  RootSum best_cost;
  for (std::size_t t = 0; t < curve.size(); ++t) {
    const RootSum cost = static_cast<detail::Int128>(curve[t].pieces) * (2 * curve[t].length + perimeter);
    if (t == 0 || compare(cost, best_cost) == Sign::Negative) {
      best = t;
      best_cost = cost;
    }
  }
  return curve[best].diagonals;
}

}  // namespace decompose_detail

Result<MixedDecomposition> decompose_mixed(const PolygonSet& p, const PolygonSet& q) {
  using namespace decompose_detail;
  const auto start = std::chrono::steady_clock::now();
  const SetPlan plan_p = plan_set(p);
  const SetPlan plan_q = plan_set(q);
  std::vector<RootSum> per_p, per_q;
  for (const SetPoint& a : plan_p.curve) per_p.push_back(piece_perimeters(plan_p, a));
  for (const SetPoint& b : plan_q.curve) per_q.push_back(piece_perimeters(plan_q, b));
  std::size_t best_a = 0, best_b = 0;
  RootSum best_cost;
  for (std::size_t a = 0; a < plan_p.curve.size(); ++a) {
    for (std::size_t b = 0; b < plan_q.curve.size(); ++b) {
      const RootSum cost = static_cast<detail::Int128>(plan_q.curve[b].pieces) * per_p[a] +
                           static_cast<detail::Int128>(plan_p.curve[a].pieces) * per_q[b];
      if ((a == 0 && b == 0) || compare(cost, best_cost) == Sign::Negative) {
        best_a = a;
        best_b = b;
        best_cost = cost;
      }
    }
  }
  MixedDecomposition result;
  result.p = build(p, plan_p, plan_p.curve[best_a]);
  result.q = build(q, plan_q, plan_q.curve[best_b]);
  result.cost = best_cost.approx();
  result.p.metrics.milliseconds = result.q.metrics.milliseconds = elapsed_ms(start);
  return result;
}

Result<Decomposition> decompose_mixed_against(const PolygonSet& p, const PolygonSet& q, const Decomposition& fixed_q) {
  using namespace decompose_detail;
  const auto start = std::chrono::steady_clock::now();
  if (fixed_q.pieces.empty()) return unsupported("mixed: the fixed decomposition of Q has no pieces");
  mpq_class pieces_area = 0, q_area = 0;
  for (const ConvexPiece& piece : fixed_q.pieces) pieces_area += twice_signed_area(piece);
  for (const PolygonWithHoles& polygon : q.polygons()) q_area += 2 * polygon.area();
  if (pieces_area != q_area) return unsupported("mixed: the fixed decomposition's pieces do not have Q's area");

  const SetPlan plan_p = plan_set(p);
  const detail::Int128 k_q = static_cast<detail::Int128>(fixed_q.pieces.size());
  const FixedPerimeter y_q = fixed_perimeter(fixed_q.pieces);
  // c(a) = k_Q X_P(a) + a Y_Q; c(a1) < c(a2) iff k_Q (X(a1) - X(a2)) + (a1 - a2) Y_Q < 0.
  auto less = [&](const SetPoint& a1, const SetPoint& a2) {
    RootSum diff = k_q * (piece_perimeters(plan_p, a1) - piece_perimeters(plan_p, a2));
    const detail::Int128 dk = static_cast<detail::Int128>(a1.pieces) - static_cast<detail::Int128>(a2.pieces);
    if (y_q.integral) return (diff + dk * y_q.small).sign() == Sign::Negative;
    std::vector<RationalRootTerm> terms = to_rational_terms(diff);
    for (const RationalRootTerm& t : y_q.big) terms.push_back({t.coef * mpq_class(detail::to_mpz(dk)), t.radicand});
    return sign_of_root_sum(terms) == Sign::Negative;
  };
  std::size_t best = 0;
  for (std::size_t a = 1; a < plan_p.curve.size(); ++a) {
    if (less(plan_p.curve[a], plan_p.curve[best])) best = a;
  }
  Decomposition result = build(p, plan_p, plan_p.curve[best]);
  result.metrics.milliseconds = elapsed_ms(start);
  return result;
}

}  // namespace msum
