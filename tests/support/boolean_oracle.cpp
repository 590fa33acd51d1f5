// SPDX-License-Identifier: Apache-2.0
// Test-only exact checks of Boolean operations (bare GMP over exact_region.hpp).
#include "support/boolean_oracle.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace msum::oracle {
namespace {

int orient(const QPoint& a, const QPoint& b, const QPoint& c) {
  return sgn((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

std::string approx(const mpq_class& v) {
  std::ostringstream out;
  out.precision(12);
  out << v.get_d();
  return out.str();
}

/// Cuts a ring at its repeated vertices into loops without repeated vertices: walking the ring,
/// a vertex already on the stack closes the loop from its earlier occurrence.
void cut_at_repeats(const QRing& ring, std::vector<QRing>* loops) {
  QRing stack;
  std::map<QPoint, std::size_t> where;  // vertex -> index on the stack
  for (const QPoint& p : ring) {
    auto it = where.find(p);
    if (it == where.end()) {
      where.emplace(p, stack.size());
      stack.push_back(p);
      continue;
    }
    // The loop stack[i..] closes at p; p itself stays on the stack.
    const std::size_t i = it->second;
    QRing loop(stack.begin() + static_cast<std::ptrdiff_t>(i), stack.end());
    for (std::size_t k = i + 1; k < stack.size(); ++k) where.erase(stack[k]);
    stack.resize(i + 1);
    if (loop.size() >= 3) loops->push_back(std::move(loop));
  }
  if (stack.size() >= 3) loops->push_back(std::move(stack));
}

/// Relinks the boundary edges of all rings so that each ring bounds one face: at a vertex where
/// several boundary edges meet, an edge u -> v continues with the outgoing edge at v first
/// clockwise from the direction v -> u (it closes the covered wedge left of u -> v). So regions
/// touching at a point become separate rings, whichever way the input linked them.
std::vector<QRing> face_rings(const QRegion& rings) {
  struct DirectedEdge {
    QPoint from, to;
    bool used = false;
  };
  // Every vertex of any ring lying inside an edge cuts it there (CGAL merges collinear edges of
  // one ring even across a vertex where the ring touches itself).
  std::vector<std::pair<double, const QPoint*>> by_x;
  for (const QRing& r : rings)
    for (const QPoint& p : r) by_x.push_back({p.x.get_d(), &p});
  std::sort(by_x.begin(), by_x.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<DirectedEdge> edges;
  for (const QRing& r : rings)
    for (std::size_t i = 0; i < r.size(); ++i) {
      const QPoint& a = r[i];
      const QPoint& b = r[(i + 1) % r.size()];
      if (a == b) continue;
      // Candidates by a conservative double box (mpq_get_d is monotone), then exactly.
      const double x0 = std::min(a.x.get_d(), b.x.get_d()), x1 = std::max(a.x.get_d(), b.x.get_d());
      std::vector<QPoint> cuts;
      auto it = std::lower_bound(by_x.begin(), by_x.end(), x0, [](const auto& e, double x) { return e.first < x; });
      for (; it != by_x.end() && it->first <= x1; ++it) {
        const QPoint& p = *it->second;
        if (p == a || p == b || orient(a, b, p) != 0) continue;
        if (std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
            p.y <= std::max(a.y, b.y))
          cuts.push_back(p);
      }
      // Along the edge from a: by distance, which is lexicographic order or its reverse.
      std::sort(cuts.begin(), cuts.end());
      cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
      if (b < a) std::reverse(cuts.begin(), cuts.end());
      QPoint from = a;
      for (const QPoint& c : cuts) {
        edges.push_back({from, c});
        from = c;
      }
      edges.push_back({from, b});
    }
  std::map<QPoint, std::vector<std::size_t>> outgoing;
  for (std::size_t i = 0; i < edges.size(); ++i) outgoing[edges[i].from].push_back(i);
  // Counter-clockwise angle from ref to d, compared exactly: half 0 is [0, pi), half 1 [pi, 2 pi).
  auto half = [](const QPoint& ref, const QPoint& d) {
    const mpq_class c = ref.x * d.y - ref.y * d.x;
    const mpq_class dot = ref.x * d.x + ref.y * d.y;
    return (c > 0 || (c == 0 && dot > 0)) ? 0 : 1;
  };
  auto ccw_less = [&](const QPoint& ref, const QPoint& d1, const QPoint& d2) {
    const int h1 = half(ref, d1), h2 = half(ref, d2);
    if (h1 != h2) return h1 < h2;
    return d1.x * d2.y - d1.y * d2.x > 0;
  };
  auto next_of = [&](std::size_t e) {
    const QPoint& v = edges[e].to;
    const std::vector<std::size_t>& out = outgoing.at(v);
    if (out.size() == 1) return out[0];
    const QPoint back{edges[e].from.x - v.x, edges[e].from.y - v.y};
    // First clockwise from `back` = the largest counter-clockwise angle from it.
    std::size_t best = out[0];
    for (std::size_t k = 1; k < out.size(); ++k) {
      const QPoint db{edges[best].to.x - v.x, edges[best].to.y - v.y};
      const QPoint dk{edges[out[k]].to.x - v.x, edges[out[k]].to.y - v.y};
      if (ccw_less(back, db, dk)) best = out[k];
    }
    return best;
  };
  std::vector<QRing> out;
  for (std::size_t start = 0; start < edges.size(); ++start) {
    if (edges[start].used) continue;
    QRing ring;
    for (std::size_t e = start; !edges[e].used; e = next_of(e)) {
      edges[e].used = true;
      ring.push_back(edges[e].from);
    }
    out.push_back(std::move(ring));
  }
  return out;
}

RatRing rat_ring(const QRing& r) {
  RatRing out;
  out.reserve(r.size());
  for (const QPoint& p : r) out.emplace_back(p.x, p.y);
  return out;
}

}  // namespace

std::string op_name(BooleanOp op) { return std::string(to_string(op)); }  // the library's names

std::optional<bool> in_boolean(const QRegion& a, const QRegion& b, BooleanOp op, const QPoint& z) {
  const Where wa = locate(a, z), wb = locate(b, z);
  if (wa == Where::Boundary || wb == Where::Boundary) return std::nullopt;
  const bool ia = wa == Where::Inside, ib = wb == Where::Inside;
  switch (op) {
    case BooleanOp::Union: return ia || ib;
    case BooleanOp::Intersection: return ia && ib;
    case BooleanOp::Difference: return ia && !ib;
    case BooleanOp::SymmetricDifference: return ia != ib;
  }
  return std::nullopt;
}

Adjudication adjudicate_boolean(const QRegion& a, const QRegion& b, BooleanOp op, const QRegion& x,
                                const QRegion& y, const BoundarySegment& s, const std::string& name_x,
                                const std::string& name_y) {
  Adjudication verdict;
  std::ostringstream out;
  const QPoint mid = s.at((s.t0 + s.t1) / 2);
  const mpq_class norm2 = mpq_class(s.dx * s.dx + s.dy * s.dy);
  int decided = 0;
  for (int k : {10, 20, 30}) {
    mpq_class f = 1;
    f /= mpq_class(mpz_class(1) << k);
    // (t1 - t0) / |d| is the length; the left normal (-dy, dx) has length |d|.
    const mpq_class scale = (s.t1 - s.t0) * f / norm2;
    for (int side : {+1, -1}) {
      const QPoint z{mid.x - side * scale * s.dy, mid.y + side * scale * s.dx};
      const std::optional<bool> truth = in_boolean(a, b, op, z);
      const Where lx = locate(x, z), ly = locate(y, z);
      out << "  probe " << (side > 0 ? "left" : "right") << " by 2^-" << k << " of the length at ~(" << approx(z.x)
          << ", " << approx(z.y) << "): truth ";
      if (!truth || lx == Where::Boundary || ly == Where::Boundary) {
        out << "undecided (on a boundary)\n";
        continue;
      }
      ++decided;
      const bool in_x = lx == Where::Inside, in_y = ly == Where::Inside;
      verdict.a_right = verdict.a_right && in_x == *truth;
      verdict.b_right = verdict.b_right && in_y == *truth;
      out << (*truth ? "in" : "out") << ", " << name_x << " " << (in_x ? "in" : "out") << ", " << name_y << " "
          << (in_y ? "in" : "out") << "\n";
    }
  }
  if (decided == 0) verdict.a_right = verdict.b_right = false;
  out << "  verdict: " << name_x << (verdict.a_right ? " right" : " WRONG") << ", " << name_y
      << (verdict.b_right ? " right" : " WRONG") << (decided == 0 ? " (no probe decided)" : "") << "\n";
  verdict.report = out.str();
  return verdict;
}

std::vector<RatPolygonWithHoles> canonical_polygons(const QRegion& rings) {
  std::vector<QRing> loops;
  for (const QRing& r : face_rings(rings)) cut_at_repeats(r, &loops);
  std::vector<QRing> outers, holes;
  std::vector<mpq_class> outer_area;
  for (QRing& l : loops) {
    const mpq_class a = twice_area(l);
    if (a > 0) {
      outer_area.push_back(a);
      outers.push_back(std::move(l));
    } else if (a < 0) {
      holes.push_back(std::move(l));
    }
  }
  std::vector<RatPolygonWithHoles> out(outers.size());
  for (std::size_t i = 0; i < outers.size(); ++i) out[i].outer = rat_ring(outers[i]);
  for (const QRing& h : holes) {
    // The midpoint of a hole edge lies on no other loop (loops meet only at shared vertices and
    // never share an edge), so it is strictly inside or outside each outer ring.
    const QPoint m{(h[0].x + h[1].x) / 2, (h[0].y + h[1].y) / 2};
    std::size_t best = outers.size();
    for (std::size_t i = 0; i < outers.size(); ++i) {
      if (best < outers.size() && outer_area[i] >= outer_area[best]) continue;
      if (locate(QRegion{outers[i]}, m) == Where::Inside) best = i;
    }
    if (best == outers.size()) throw std::runtime_error("canonical_polygons: a hole outside every outer ring");
    out[best].holes.push_back(rat_ring(h));
  }
  canonicalize(out);
  return out;
}

std::string QPointsAndSegments::to_string() const {
  std::ostringstream out;
  out << points.size() << " points";
  for (std::size_t i = 0; i < points.size() && i < 6; ++i) out << " " << oracle::to_string(points[i]);
  out << "; " << segments.size() << " segments";
  for (std::size_t i = 0; i < segments.size() && i < 6; ++i)
    out << " [" << oracle::to_string(segments[i].first) << " - " << oracle::to_string(segments[i].second) << "]";
  return out.str();
}

QPointsAndSegments to_q(const PointsAndSegments& s) {
  QPointsAndSegments out;
  for (const RatPoint& p : s.points) out.points.push_back({p.x(), p.y()});
  for (const auto& [p, q] : s.segments) out.segments.push_back({{p.x(), p.y()}, {q.x(), q.y()}});
  return out;
}

QPointsAndSegments expected_intersection_degenerate(const QRegion& a, const QRegion& b, const QRegion& r) {
  QPointsAndSegments out;
  // Segments: A's maximal boundary pieces against B's on the same line, opposite direction.
  const std::vector<BoundarySegment> ca = canonical_boundary(a), cb = canonical_boundary(b);
  std::map<std::tuple<mpz_class, mpz_class, mpq_class>, std::vector<const BoundarySegment*>> by_line;
  for (const BoundarySegment& s : cb) by_line[{s.dx, s.dy, s.offset}].push_back(&s);
  for (const BoundarySegment& s : ca) {
    // The same line traversed the other way: direction (-dx, -dy), offset -offset, t -> -t.
    auto it = by_line.find({-s.dx, -s.dy, -s.offset});
    if (it == by_line.end()) continue;
    for (const BoundarySegment* o : it->second) {
      const mpq_class o0 = -o->t1, o1 = -o->t0;
      const mpq_class lo = std::max(s.t0, o0), hi = std::min(s.t1, o1);
      // Members of one region may overlap: an edge inside the region is no boundary of it, and
      // the intersection has area there.
      if (lo < hi && locate(r, s.at((lo + hi) / 2)) == Where::Outside) {
        QPoint p = s.at(lo), q = s.at(hi);
        if (q < p) std::swap(p, q);
        out.segments.push_back({p, q});
      }
    }
  }
  std::sort(out.segments.begin(), out.segments.end());
  auto on_degenerate_segment = [&](const QPoint& p) {
    for (const auto& [u, v] : out.segments)
      if (orient(u, v, p) == 0 && !(p < u) && !(v < p)) return true;
    return false;
  };
  auto touch = [&](const QRegion& from, const QRegion& other) {
    for (const QRing& ring : from)
      for (const QPoint& p : ring)
        if (locate(other, p) == Where::Boundary && locate(r, p) == Where::Outside && !on_degenerate_segment(p))
          out.points.push_back(p);
  };
  touch(a, b);
  touch(b, a);
  std::sort(out.points.begin(), out.points.end());
  out.points.erase(std::unique(out.points.begin(), out.points.end()), out.points.end());
  return out;
}

}  // namespace msum::oracle
