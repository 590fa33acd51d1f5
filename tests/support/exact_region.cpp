// SPDX-License-Identifier: Apache-2.0
// Test-only exact regions: canonical boundaries, point location and the point oracle (bare GMP).
#include "support/exact_region.hpp"

#include <algorithm>
#include <sstream>

namespace msum::oracle {
namespace {

int orient(const QPoint& a, const QPoint& b, const QPoint& c) {
  const mpq_class v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return sgn(v);
}

/// p is collinear with [a, b]: is it within the segment's box?
bool within_box(const QPoint& p, const QPoint& a, const QPoint& b) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool on_closed_segment(const QPoint& p, const QPoint& a, const QPoint& b) {
  return orient(a, b, p) == 0 && within_box(p, a, b);
}

bool closed_segments_meet(const QPoint& a, const QPoint& b, const QPoint& c, const QPoint& d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within_box(c, a, b)) || (o2 == 0 && within_box(d, a, b)) ||
         (o3 == 0 && within_box(a, c, d)) || (o4 == 0 && within_box(b, c, d));
}

/// Edge with a double bounding box. mpq_get_d is monotone, so disjoint double boxes prove that
/// the exact boxes are disjoint: an exact filter.
struct Edge {
  const QPoint* a;
  const QPoint* b;
  double x0, x1, y0, y1;
};

std::vector<Edge> edges_of(const QRegion& region) {
  std::vector<Edge> edges;
  for (const QRing& ring : region)
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const QPoint& a = ring[i];
      const QPoint& b = ring[(i + 1) % ring.size()];
      const double ax = a.x.get_d(), bx = b.x.get_d(), ay = a.y.get_d(), by = b.y.get_d();
      edges.push_back({&a, &b, std::min(ax, bx), std::max(ax, bx), std::min(ay, by), std::max(ay, by)});
    }
  return edges;
}

QRing ring_of(const RatRing& ring) {
  QRing out;
  out.reserve(ring.size());
  for (const RatPoint& p : ring) out.push_back({p.x(), p.y()});
  return out;
}

QRing ring_of(const Ring& ring) {
  QRing out;
  out.reserve(ring.size());
  for (const Point& p : ring) out.push_back({mpq_class(mpz_class(std::to_string(p.x))), mpq_class(mpz_class(std::to_string(p.y)))});
  return out;
}

std::string approx(const mpq_class& v) {
  std::ostringstream out;
  out.precision(12);
  out << v.get_d();
  return out.str();
}

}  // namespace

std::string to_string(const QPoint& p) { return "(" + p.x.get_str() + ", " + p.y.get_str() + ")"; }

QRegion region_of(const std::vector<RatPolygonWithHoles>& polygons) {
  QRegion region;
  for (const RatPolygonWithHoles& p : polygons) {
    region.push_back(ring_of(p.outer));
    for (const RatRing& h : p.holes) region.push_back(ring_of(h));
  }
  return region;
}

QRegion region_of(const PolygonWithHoles& polygon) {
  QRegion region{ring_of(polygon.outer().vertices())};
  for (const Polygon& h : polygon.holes()) region.push_back(ring_of(h.vertices()));
  // PolygonWithHoles promises this orientation; normalise anyway so the oracle never inherits a bug.
  if (twice_area(region[0]) < 0) std::reverse(region[0].begin(), region[0].end());
  for (std::size_t i = 1; i < region.size(); ++i)
    if (twice_area(region[i]) > 0) std::reverse(region[i].begin(), region[i].end());
  return region;
}

QRegion region_of(const PolygonSet& set) {
  QRegion region;
  for (const PolygonWithHoles& p : set.polygons()) {
    QRegion r = region_of(p);
    region.insert(region.end(), r.begin(), r.end());
  }
  return region;
}

QRegion region_of_rings(const std::vector<Ring>& rings) {
  QRegion region;
  for (std::size_t i = 0; i < rings.size(); ++i) {
    QRing r = ring_of(rings[i]);
    const mpq_class a = twice_area(r);
    if ((i == 0 && a < 0) || (i > 0 && a > 0)) std::reverse(r.begin(), r.end());
    region.push_back(std::move(r));
  }
  return region;
}

mpq_class twice_area(const QRing& ring) {
  mpq_class sum = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const QPoint& a = ring[i];
    const QPoint& b = ring[(i + 1) % ring.size()];
    sum += a.x * b.y - a.y * b.x;
  }
  return sum;
}

mpq_class area(const QRegion& region) {
  mpq_class sum = 0;
  for (const QRing& r : region) sum += twice_area(r);
  return sum / 2;
}

QPoint BoundarySegment::at(const mpq_class& t) const {
  const mpq_class n = mpq_class(dx * dx + dy * dy);
  return {(dx * t - dy * offset) / n, (dy * t + dx * offset) / n};
}

std::string BoundarySegment::to_string() const {
  const QPoint a = source(), b = target();
  return msum::oracle::to_string(a) + " -> " + msum::oracle::to_string(b) + "  [~(" + approx(a.x) + ", " +
         approx(a.y) + ") -> (" + approx(b.x) + ", " + approx(b.y) + ")]";
}

bool operator<(const BoundarySegment& a, const BoundarySegment& b) {
  if (a.dx != b.dx) return a.dx < b.dx;
  if (a.dy != b.dy) return a.dy < b.dy;
  if (a.offset != b.offset) return a.offset < b.offset;
  if (a.t0 != b.t0) return a.t0 < b.t0;
  return a.t1 < b.t1;
}

std::vector<BoundarySegment> canonical_boundary(const QRegion& region) {
  std::vector<BoundarySegment> pieces;
  for (const QRing& ring : region)
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const QPoint& a = ring[i];
      const QPoint& b = ring[(i + 1) % ring.size()];
      if (a == b) continue;
      const mpq_class ex = b.x - a.x, ey = b.y - a.y;
      // Primitive integer direction: clear denominators, divide by the gcd (sign kept).
      mpz_class l;
      mpz_lcm(l.get_mpz_t(), ex.get_den_mpz_t(), ey.get_den_mpz_t());
      mpz_class ix = ex.get_num() * (l / ex.get_den());
      mpz_class iy = ey.get_num() * (l / ey.get_den());
      mpz_class g;
      mpz_gcd(g.get_mpz_t(), ix.get_mpz_t(), iy.get_mpz_t());
      ix /= g;
      iy /= g;
      BoundarySegment s;
      s.dx = ix;
      s.dy = iy;
      s.offset = ix * a.y - iy * a.x;
      s.t0 = ix * a.x + iy * a.y;
      s.t1 = ix * b.x + iy * b.y;
      pieces.push_back(std::move(s));
    }
  std::sort(pieces.begin(), pieces.end());
  std::vector<BoundarySegment> merged;
  for (BoundarySegment& s : pieces) {
    if (!merged.empty()) {
      BoundarySegment& m = merged.back();
      if (m.dx == s.dx && m.dy == s.dy && m.offset == s.offset && s.t0 <= m.t1) {
        if (s.t1 > m.t1) m.t1 = s.t1;
        continue;
      }
    }
    merged.push_back(std::move(s));
  }
  return merged;
}

std::string RegionDiff::describe(const std::string& name_a, const std::string& name_b) const {
  std::ostringstream out;
  out << "area " << name_a << " = " << area_a.get_str() << " (~" << approx(area_a) << "), area " << name_b
      << " = " << area_b.get_str() << " (~" << approx(area_b) << ")\n";
  out << only_a.size() << " maximal boundary segments only in " << name_a << ", " << only_b.size() << " only in "
      << name_b << "\n";
  if (!only_a.empty()) out << "first only in " << name_a << ": " << only_a.front().to_string() << "\n";
  if (!only_b.empty()) out << "first only in " << name_b << ": " << only_b.front().to_string() << "\n";
  return out.str();
}

RegionDiff compare_regions(const QRegion& a, const QRegion& b) {
  RegionDiff d;
  d.area_a = area(a);
  d.area_b = area(b);
  const std::vector<BoundarySegment> ca = canonical_boundary(a), cb = canonical_boundary(b);
  std::set_difference(ca.begin(), ca.end(), cb.begin(), cb.end(), std::back_inserter(d.only_a));
  std::set_difference(cb.begin(), cb.end(), ca.begin(), ca.end(), std::back_inserter(d.only_b));
  return d;
}

const char* to_string(Where where) {
  switch (where) {
    case Where::Outside: return "outside";
    case Where::Boundary: return "boundary";
    case Where::Inside: return "inside";
  }
  return "?";
}

Where locate(const QRegion& region, const QPoint& p) {
  long winding = 0;
  for (const QRing& ring : region)
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const QPoint& a = ring[i];
      const QPoint& b = ring[(i + 1) % ring.size()];
      if (on_closed_segment(p, a, b)) return Where::Boundary;
      if (a.y <= p.y && p.y < b.y && orient(a, b, p) > 0) ++winding;
      if (b.y <= p.y && p.y < a.y && orient(a, b, p) < 0) --winding;
    }
  return winding > 0 ? Where::Inside : Where::Outside;
}

bool regions_intersect(const QRegion& a, const QRegion& b) {
  const std::vector<Edge> ea = edges_of(a), eb = edges_of(b);
  for (const Edge& e : ea)
    for (const Edge& f : eb) {
      if (e.x1 < f.x0 || f.x1 < e.x0 || e.y1 < f.y0 || f.y1 < e.y0) continue;
      if (closed_segments_meet(*e.a, *e.b, *f.a, *f.b)) return true;
    }
  for (const QRing& r : b)
    if (!r.empty() && locate(a, r.front()) != Where::Outside) return true;
  for (const QRing& r : a)
    if (!r.empty() && locate(b, r.front()) != Where::Outside) return true;
  return false;
}

bool in_minkowski_sum(const QRegion& p, const QRegion& q, const QPoint& z) {
  // z - Q: a point reflection keeps every ring's orientation, so interiors stay on the left.
  QRegion zq = q;
  for (QRing& r : zq)
    for (QPoint& v : r) v = {z.x - v.x, z.y - v.y};
  return regions_intersect(p, zq);
}

Adjudication adjudicate(const QRegion& p, const QRegion& q, const QRegion& a, const QRegion& b,
                        const BoundarySegment& s, const std::string& name_a, const std::string& name_b) {
  Adjudication verdict;
  std::ostringstream out;
  const QPoint mid = s.at((s.t0 + s.t1) / 2);
  const mpq_class norm2 = mpq_class(s.dx * s.dx + s.dy * s.dy);
  for (int k : {10, 20}) {
    mpq_class f = 1;
    f /= mpq_class(mpz_class(1) << k);
    // (t1 - t0) / |d| is the length; the left normal (-dy, dx) has length |d|.
    const mpq_class scale = (s.t1 - s.t0) * f / norm2;
    for (int side : {+1, -1}) {
      const QPoint z{mid.x - side * scale * s.dy, mid.y + side * scale * s.dx};
      const bool truth = in_minkowski_sum(p, q, z);
      const bool in_a = locate(a, z) != Where::Outside;
      const bool in_b = locate(b, z) != Where::Outside;
      verdict.a_right = verdict.a_right && in_a == truth;
      verdict.b_right = verdict.b_right && in_b == truth;
      out << "  probe " << (side > 0 ? "left" : "right") << " by 2^-" << k << " of the length at ~("
          << approx(z.x) << ", " << approx(z.y) << "): oracle " << (truth ? "in" : "out") << ", " << name_a << " "
          << (in_a ? "in" : "out") << ", " << name_b << " " << (in_b ? "in" : "out") << "\n";
    }
  }
  out << "  verdict: " << name_a << (verdict.a_right ? " right" : " WRONG") << ", " << name_b
      << (verdict.b_right ? " right" : " WRONG") << "\n";
  verdict.report = out.str();
  return verdict;
}

}  // namespace msum::oracle
