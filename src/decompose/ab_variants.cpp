// SPDX-License-Identifier: Apache-2.0
// Minimal-length angle-"bisector" decomposition (paper Section 5.3): the shortest one or two chords.
//
// The reflex input corners are visited in AB order (outer ring, then holes, each in ring
// order). A corner that earlier chords eliminated (no reflex part left in any face) is skipped.
// Otherwise let K be its remaining reflex part, in face F, with apex v and sides toward `out`
// and `in` (steiner_faces.hpp). A chord from v eliminates K alone when its direction splits K
// into two angles of at most 180 degrees (the closed "splitting sector"); two chords eliminate
// it when they cut K into three such angles; more are never needed (the paper: of three
// eliminating chords one can be dropped). Candidate chord ends, each the first point of F's
// boundary on the ray from v (the open chord meets nothing):
//   (a) the end of the AB chord (footnote 5's direction, as in angle_bisector.cpp);
//   (b) the ends of the two edge extensions, the rays from v along v - out and v - in (the two
//       sides of the splitting sector);
//   (c) every vertex of F (input vertex or Steiner point) that v sees strictly inside K;
//   (d) every perpendicular foot: the orthogonal projection of v on the line of an edge of F,
//       when it lies inside that edge and v sees it strictly inside K.
// Singles are the candidates whose direction lies in the splitting sector; pairs are two
// candidates in different directions cutting K into three angles of at most 180. The method
// takes the single or pair of least total Euclidean length. Ties: a single before a pair; among
// singles one that ends at another reflex corner and eliminates it too (along a collinear
// chain, say), then the first found in the order above. Why these candidates suffice:
//   * The best single is the shortest eliminating chord from v over all boundary points. The
//     nearest point q of the boundary visible from v inside the splitting sector is a vertex
//     (c), a foot (d) if it lies inside an edge's visible part, or an end of that visible part:
//     a vertex, a point on a side of the sector (b), or a point behind a vertex u on the same
//     ray; the last is impossible, u being nearer.
//   * A pair is only best among candidate ends (a)-(d): the exact optimum over all pairs of
//     boundary points (e.g. two collinear chords, a cut through v by a straight line) is not
//     searched for.
// Candidates no shorter than the best single so far are dropped before their visibility test
// (a pair holding one is longer than that single), which keeps the search near v in practice.
// Lengths are compared exactly: squared lengths are rationals; a sum of two lengths against one
// or two lengths is decided by the kernel's compare_root_sums (a double filter with a proven
// error bound, then the exact root-sum sign; kernel_metrics.hpp).
// Complexity: per reflex corner, in a face of m positions, O(m) candidates (a double box filter
// against the best single's length first), O(m) per visibility test of the c candidates that
// survive the length bound, O(c^2) pairs, and O(m) to cut the face: O(r m c + r c^2) overall,
// O(r n^2) in the worst case. Predicates: orientation (also for the angular order around v),
// on_segment, segments_intersect, in_segment_interior, line_intersection for the feet,
// shoot_ray (all exact); squared lengths by the kernel's squared_distance.
#include <algorithm>
#include <cmath>
#include <limits>

#include "msum/kernel_metrics.hpp"
#include "decompose/steiner_faces.hpp"

namespace msum::decompose_detail {

namespace {

// ---- Candidates --------------------------------------------------------------------------------

struct Candidate {
  RatPoint end;
  mpq_class length2;
  bool single = false;          // eliminates the corner alone
  bool eliminates_end = false;  // ends at a reflex corner, which it splits into convex angles
};

// v + (b - a) rotated by 90 degrees: a point on the perpendicular to line ab through v.
RatPoint perpendicular_through(const RatPoint& v, const RatPoint& a, const RatPoint& b) {
  return v + perpendicular(a, b);
}

// |q - v| > bound is certain from the doubles alone along one axis: fx, fy are within 2^-51
// relative of the exact coordinates, the difference adds 2^-53.
bool surely_farther(double qv, double vv, double bound) {
  const double diff = std::fabs(qv - vv);
  return diff * (1 - 0x1p-52) - 0x1p-50 * (std::fabs(qv) + std::fabs(vv)) > bound;
}

class ShortestElimination {
 public:
  ShortestElimination(const Face& face, const FacePosition& at, const RatPoint& ab_toward)
      : face_(face), corner_(face.corner(at)), edges_(face.edges()) {
    for (const FacePosition& p : face.reflex_positions()) reflex_.push_back(face.corner(p));
    const RatPoint& v = corner_.apex;
    // (a) and (b): always singles.
    add_hit(ab_toward);
    add_hit(v + (v - corner_.out));
    add_hit(v + (v - corner_.in));
    for (const Candidate& c : candidates_) MSUM_CHECK(c.single);
  }

  std::vector<Segment> run() {
    const RatPoint& v = corner_.apex;
    // (c) Vertices, and (d) feet, both shorter than the best single so far.
    for (const RatRing& cycle : face_.cycles) {
      for (const RatPoint& p : cycle) {
        if (p == v || too_far(p)) continue;
        consider(p);
      }
    }
    for (const Segment& e : edges_) {
      if (e.a == v || e.b == v || edge_too_far(e)) continue;
      if (orientation(e.a, e.b, v) == Sign::Zero) continue;  // v on the line: the foot is v
      const RatPoint foot = line_intersection(e.a, e.b, v, perpendicular_through(v, e.a, e.b));
      if (in_segment_interior(foot, e.a, e.b)) consider(foot);
    }
    return choose();
  }

 private:
  // A single from a ray along `toward` (pointing into the corner).
  void add_hit(const RatPoint& toward) {
    MSUM_CHECK(points_into(corner_, toward));
    RatPoint end = shoot_ray(corner_.apex, toward, edges_, none_);
    push(std::move(end));
  }

  // The chord to `end` also eliminates a reflex corner there.
  bool eliminates_end(const RatPoint& end) const {
    for (const FaceCorner& c : reflex_) {
      if (c.apex == end && points_into(c, corner_.apex) && splits_convex(c, corner_.apex)) return true;
    }
    return false;
  }

  // Shorter, or as long and also eliminating the far end while the best does not.
  bool better_single(const Candidate& c) const {
    if (!best_single_) return true;
    const Candidate& best = candidates_[*best_single_];
    const int order = cmp(c.length2, best.length2);
    return order < 0 || (order == 0 && c.eliminates_end && !best.eliminates_end);
  }

  void push(RatPoint end) {
    for (const Candidate& c : candidates_) {
      if (c.end == end) return;
    }
    Candidate c{end, squared_distance(corner_.apex, end), splits_convex(corner_, end), false};
    c.eliminates_end = eliminates_end(c.end);
    if (c.single && better_single(c)) {
      best_single_ = candidates_.size();
      bound_ = std::sqrt(c.length2.get_d()) * (1 + 0x1p-40);
    }
    candidates_.push_back(std::move(c));
  }

  // Keeps p if it is shorter than the best single (or as long and eliminating its end), points
  // into the corner and is visible.
  void consider(const RatPoint& p) {
    if (!points_into(corner_, p)) return;
    const int order = cmp(squared_distance(corner_.apex, p), candidates_[*best_single_].length2);
    if (order > 0 || (order == 0 && !eliminates_end(p))) return;
    if (!clear_segment(face_, corner_.apex, p)) return;
    push(p);
  }

  bool too_far(const RatPoint& p) const {
    const RatPoint& v = corner_.apex;
    return surely_farther(p.fx(), v.fx(), bound_) || surely_farther(p.fy(), v.fy(), bound_);
  }

  // The edge's bounding box lies farther than the bound from v along one axis.
  bool edge_too_far(const Segment& e) const {
    const RatPoint& v = corner_.apex;
    auto axis = [&](double a, double b, double c) {
      const bool a_far = surely_farther(a, c, bound_), b_far = surely_farther(b, c, bound_);
      return a_far && b_far && ((a > c) == (b > c));
    };
    return axis(e.a.fx(), e.b.fx(), v.fx()) || axis(e.a.fy(), e.b.fy(), v.fy());
  }

  // Counter-clockwise from the corner's first side: true when p comes strictly before q.
  bool before(const RatPoint& p, const RatPoint& q) const {
    auto half = [&](const RatPoint& t) {
      const Sign s = orientation(corner_.apex, corner_.out, t);
      return s == Sign::Positive ? 0 : (s == Sign::Zero ? 1 : 2);
    };
    const int hp = half(p), hq = half(q);
    if (hp != hq) return hp < hq;
    return orientation(corner_.apex, p, q) == Sign::Positive;
  }

  std::vector<Segment> choose() {
    const Candidate& single = candidates_[*best_single_];
    // Pairs: only candidates shorter than the best single can help.
    std::vector<const Candidate*> pool;
    for (const Candidate& c : candidates_) {
      if (!c.single && c.length2 < single.length2) pool.push_back(&c);
    }
    std::sort(pool.begin(), pool.end(), [&](const Candidate* a, const Candidate* b) { return before(a->end, b->end); });
    const RatPoint& v = corner_.apex;
    const mpq_class zero = 0;
    const Candidate* best_first = nullptr;
    const Candidate* best_second = nullptr;
    double best_length = std::sqrt(single.length2.get_d());
    std::vector<double> length(pool.size());
    for (std::size_t i = 0; i < pool.size(); ++i) length[i] = std::sqrt(pool[i]->length2.get_d());
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (orientation(v, corner_.out, pool[i]->end) == Sign::Negative) break;  // later ones too
      for (std::size_t j = i + 1; j < pool.size(); ++j) {
        // Far longer than the best so far (the margin dwarfs the doubles' error): skip.
        if (length[i] + length[j] > best_length * (1 + 0x1p-30)) continue;
        if (orientation(v, pool[i]->end, pool[j]->end) == Sign::Negative) continue;
        if (orientation(v, pool[j]->end, corner_.in) == Sign::Negative) continue;
        if (!before(pool[i]->end, pool[j]->end)) continue;  // the same direction
        const Sign versus = best_first ? compare_root_sums(pool[i]->length2, pool[j]->length2, best_first->length2,
                                                           best_second->length2)
                                       : compare_root_sums(pool[i]->length2, pool[j]->length2, single.length2, zero);
        if (versus != Sign::Negative) continue;
        best_first = pool[i];
        best_second = pool[j];
        best_length = length[i] + length[j];
      }
    }
    if (!best_first) return {{v, single.end}};
    return {{v, best_first->end}, {v, best_second->end}};
  }

  const Face& face_;
  const FaceCorner corner_;
  const std::vector<Segment> edges_;
  const std::vector<Segment> none_;
  std::vector<FaceCorner> reflex_;  // the face's reflex corners
  std::vector<Candidate> candidates_;
  std::optional<std::size_t> best_single_;
  double bound_ = std::numeric_limits<double>::infinity();  // above the best single's length
};

}  // namespace

MethodOutput min_length_angle_bisector(const PolygonWithHoles& polygon) {
  const Boundary boundary = make_boundary(polygon);
  const InputCorners corners(boundary);
  FaceSet faces(corners, initial_faces(boundary));
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const std::optional<FaceSet::Where> where = faces.where(k);
    if (!where) continue;  // eliminated by earlier chords
    const std::vector<Segment> chords =
        ShortestElimination(faces.face(where->face), where->at, corners.ab_toward(k)).run();
    faces.split(where->face, chords);
  }
  return faces.finish_with_ab();  // every face is convex by now: no AB chord is added
}

}  // namespace msum::decompose_detail
