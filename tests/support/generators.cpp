// SPDX-License-Identifier: Apache-2.0
// Seeded, platform-independent generators of the paper's polygon families (see generators.hpp).
#include "support/generators.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <sstream>

namespace msum::gen {
namespace {

__extension__ typedef __int128 Int128;

/// Portable uniform integers from mt19937_64: rejection sampling on the raw 64-bit words.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [lo, hi] (inclusive, lo <= hi).
  Coord uniform(Coord lo, Coord hi) {
    MSUM_CHECK(lo <= hi);
    const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1;  // 0 means 2^64
    std::uint64_t x = engine_();
    if (range == 0) return static_cast<Coord>(x);
    // 2^64 mod range: words below it are rejected so that every residue is equally likely.
    const std::uint64_t reject_below = (0 - range) % range;
    while (x < reject_below) x = engine_();
    return lo + static_cast<Coord>(x % range);
  }

 private:
  std::mt19937_64 engine_;
};

/// Nearest integer to n / d (d > 0), ties away from zero.
Coord round_div(Int128 n, Int128 d) {
  const Int128 q = n >= 0 ? (2 * n + d) / (2 * d) : -((-2 * n + d) / (2 * d));
  return static_cast<Coord>(q);
}

/// Angle resolution: a full turn is kTurn steps, a quarter turn kQuarter steps.
constexpr Coord kQuarter = Coord{1} << 16;
constexpr Coord kTurn = 4 * kQuarter;

/// The point at angle step `a` (in [0, kTurn)) on the circle of radius r around c, rounded to
/// the grid. Within a quarter turn, t = k / kQuarter gives the rational point
/// r ((1 - t^2), 2t) / (1 + t^2) at angle 2 atan(t), which grows with k; whole quarter turns are
/// exact rotations. Integer arithmetic only, so every platform rounds alike.
Point circle_point(Coord a, Coord r, Point c) {
  MSUM_CHECK(a >= 0 && a < kTurn);
  const Int128 k = a % kQuarter;
  const Int128 kk = Int128{kQuarter} * kQuarter;
  const Int128 den = kk + k * k;
  Coord x = round_div(Int128{r} * (kk - k * k), den);
  Coord y = round_div(Int128{r} * 2 * k * kQuarter, den);
  for (Coord q = a / kQuarter; q > 0; --q) {
    const Coord t = x;
    x = -y;
    y = t;
  }
  return {c.x + x, c.y + y};
}

/// Calls make(seed), make(seed + 1), ... until from_rings accepts the rings.
template <class Make>
std::vector<Ring> with_retry(std::uint64_t seed, std::uint64_t* seed_used, Make make) {
  for (std::uint64_t s = seed; s < seed + 1000; ++s) {
    std::vector<Ring> rings = make(s);
    if (PolygonWithHoles::from_rings(rings).ok()) {
      if (seed_used != nullptr) *seed_used = s;
      return rings;
    }
  }
  throw InternalError("generator found no valid polygon in 1000 seeds from " + std::to_string(seed));
}

/// Maps lattice coordinates to the output grid: centre (cx, cy) goes to the origin and the
/// half-extent `half` to about `scale`, by an integer factor (so shapes stay exactly similar).
void fit(std::vector<Ring>& rings, Coord cx, Coord cy, Coord half, Coord scale) {
  const Coord f = std::max<Coord>(1, scale / std::max<Coord>(1, half));
  for (Ring& ring : rings)
    for (Point& p : ring) p = {(p.x - cx) * f, (p.y - cy) * f};
}

Ring reversed(Ring r) {
  std::reverse(r.begin(), r.end());
  return r;
}

/// Alternating outer/inner radii at jittered, evenly spaced angles around c.
Ring star_ring(Rng& rng, int n_spikes, Point c, Coord out_lo, Coord out_hi, Coord in_lo, Coord in_hi) {
  MSUM_CHECK(n_spikes >= 2 && 2 * n_spikes <= kTurn / 4);
  const int m = 2 * n_spikes;
  const Coord spacing = kTurn / m;
  Ring ring;
  ring.reserve(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) {
    const Coord a = i * spacing + rng.uniform(0, spacing / 2);
    const Coord r = (i % 2 == 0) ? rng.uniform(out_lo, out_hi) : rng.uniform(in_lo, in_hi);
    ring.push_back(circle_point(a, r, c));
  }
  return ring;
}

/// A small convex polygon inscribed in the circle of radius rho around c, k >= 3 vertices, one in
/// each of k equal angular slots (so neighbours stay apart after rounding); counter-clockwise.
Ring convex_ring(Rng& rng, int k, Point c, Coord rho) {
  const Coord slot = kTurn / k;
  Ring ring;
  for (int i = 0; i < k; ++i) ring.push_back(circle_point(i * slot + rng.uniform(0, slot / 2), rho, c));
  return ring;
}

/// The free hole of lattice cell (cx, cy) of size 100 whose lower-left corner is origin:
/// a convex polygon at least 2 units away from the cell's border; clockwise.
Ring cell_hole(Rng& rng, Point origin, Coord cx, Coord cy) {
  const Coord cell = 100;
  const Coord rho = rng.uniform(20, 40);
  const Coord slack = cell / 2 - rho - 3;
  const Point centre{origin.x + cx * cell + cell / 2 + rng.uniform(-slack, slack),
                     origin.y + cy * cell + cell / 2 + rng.uniform(-slack, slack)};
  return reversed(convex_ring(rng, static_cast<int>(rng.uniform(3, 8)), centre, rho));
}

Coord ceil_sqrt(Coord n) {
  Coord g = 1;
  while (g * g < n) ++g;
  return g;
}

/// Comb teeth description in lattice units.
struct Tooth {
  Coord x, w, h;
};

/// The comb ring: spine [0, W] x [0, s] and teeth [x, x + w] x [s, s + h], counter-clockwise.
Ring comb_ring(const std::vector<Tooth>& teeth, Coord s) {
  const Tooth& last = teeth.back();
  const Coord width = last.x + last.w;
  Ring ring{{0, 0}, {width, 0}};
  for (std::size_t i = teeth.size(); i-- > 0;) {
    const Tooth& t = teeth[i];
    if (i + 1 != teeth.size()) ring.push_back({t.x + t.w, s});
    ring.push_back({t.x + t.w, s + t.h});
    ring.push_back({t.x, s + t.h});
    if (i != 0) ring.push_back({t.x, s});
  }
  return ring;
}

}  // namespace

std::vector<Ring> star(int n_spikes, std::uint64_t seed, Coord scale, std::uint64_t* seed_used) {
  return with_retry(seed, seed_used, [&](std::uint64_t s) {
    Rng rng(s);
    return std::vector<Ring>{star_ring(rng, n_spikes, {0, 0}, scale * 85 / 100, scale, scale * 20 / 100,
                                       scale * 50 / 100)};
  });
}

std::vector<Ring> comb(int teeth, std::uint64_t seed, Coord scale, std::uint64_t* seed_used) {
  MSUM_CHECK(teeth >= 1);
  return with_retry(seed, seed_used, [&](std::uint64_t s) {
    Rng rng(s);
    const Coord spine = rng.uniform(3, 6);
    std::vector<Tooth> ts;
    Coord x = 0, top = 0;
    for (int i = 0; i < teeth; ++i) {
      if (i > 0) x += rng.uniform(2, 6);  // gap
      const Tooth t{x, rng.uniform(2, 6), rng.uniform(10, 30)};
      ts.push_back(t);
      x += t.w;
      top = std::max(top, spine + t.h);
    }
    std::vector<Ring> rings{comb_ring(ts, spine)};
    fit(rings, x / 2, top / 2, std::max(x, top) / 2, scale);
    return rings;
  });
}

std::vector<Ring> fork(int teeth, std::uint64_t seed, Coord scale, std::uint64_t* seed_used) {
  MSUM_CHECK(teeth >= 1);
  return with_retry(seed, seed_used, [&](std::uint64_t s) {
    Rng rng(s);
    const Coord spine = rng.uniform(3, 6);
    struct Prongs {
      Coord x, left, notch, right, base, tip_left, tip_right;
    };
    std::vector<Prongs> ps;
    Coord x = 0, top = 0;
    for (int i = 0; i < teeth; ++i) {
      if (i > 0) x += rng.uniform(2, 6);
      Prongs p{};
      p.x = x;
      p.left = rng.uniform(1, 3);
      p.notch = rng.uniform(1, 3);
      p.right = rng.uniform(1, 3);
      p.base = spine + rng.uniform(8, 16);
      p.tip_left = p.base + rng.uniform(2, 10);
      p.tip_right = p.base + rng.uniform(2, 10);
      ps.push_back(p);
      x += p.left + p.notch + p.right;
      top = std::max({top, p.tip_left, p.tip_right});
    }
    const Coord width = x;
    Ring ring{{0, 0}, {width, 0}};
    for (std::size_t i = ps.size(); i-- > 0;) {
      const Prongs& p = ps[i];
      const Coord xr = p.x + p.left + p.notch + p.right;
      if (i + 1 != ps.size()) ring.push_back({xr, spine});
      ring.push_back({xr, p.tip_right});
      ring.push_back({xr - p.right, p.tip_right});
      ring.push_back({xr - p.right, p.base});
      ring.push_back({p.x + p.left, p.base});
      ring.push_back({p.x + p.left, p.tip_left});
      ring.push_back({p.x, p.tip_left});
      if (i != 0) ring.push_back({p.x, spine});
    }
    std::vector<Ring> rings{ring};
    fit(rings, width / 2, top / 2, std::max(width, top) / 2, scale);
    return rings;
  });
}

std::vector<Ring> knife(int serrations, std::uint64_t seed, Coord scale, std::uint64_t* seed_used) {
  MSUM_CHECK(serrations >= 1);
  return with_retry(seed, seed_used, [&](std::uint64_t s) {
    Rng rng(s);
    const Coord step = 4;
    const Coord thickness = rng.uniform(2, 4);
    const Coord handle_len = rng.uniform(12, 20);
    const Coord handle_rise = rng.uniform(2, 5);
    const Coord length = serrations * step;
    Ring ring{{-handle_len, -handle_rise}, {0, -handle_rise}, {0, 0}, {length, 0}};
    Coord top = thickness + handle_rise;
    for (int i = 0; i < serrations; ++i) {
      const Coord depth = rng.uniform(1, 4);
      top = std::max(top, thickness + depth);
      ring.push_back({length - i * step - step / 2, thickness + depth});
      ring.push_back({length - (i + 1) * step, thickness});
    }
    ring.push_back({0, thickness + handle_rise});
    ring.push_back({-handle_len, thickness + handle_rise});
    std::vector<Ring> rings{ring};
    const Coord cx = (length - handle_len) / 2;
    const Coord cy = (top - handle_rise) / 2;
    fit(rings, cx, cy, std::max(length + handle_len, top + handle_rise) / 2, scale);
    return rings;
  });
}

std::vector<Ring> random_simple(int n, std::uint64_t seed, Coord scale, std::uint64_t* seed_used) {
  MSUM_CHECK(n >= 3 && n <= kTurn / 4);
  return with_retry(seed, seed_used, [&](std::uint64_t s) {
    Rng rng(s);
    std::set<Coord> angles;
    while (static_cast<int>(angles.size()) < n) angles.insert(rng.uniform(0, kTurn - 1));
    Ring ring;
    for (Coord a : angles) ring.push_back(circle_point(a, rng.uniform(std::max<Coord>(1, scale / 10), scale), {0, 0}));
    return std::vector<Ring>{ring};
  });
}

std::vector<Ring> notched(int n, int r, std::uint64_t seed, bool shallow, Coord scale, std::uint64_t* seed_used) {
  MSUM_CHECK(r >= 1 && 3 * r <= n && n <= kTurn / 64);
  const Coord spacing = kTurn / n;
  // Shallow notches just inside the chord between their neighbours (radius cos(2 pi / n) scale):
  // [0.97, 0.995] scale where that is below the chord, closer to it for small n.
  const double chord = std::cos(2 * 3.14159265358979323846 / n);
  const Coord shallow_lo = static_cast<Coord>(std::min(0.97, chord - 0.05) * static_cast<double>(scale));
  const Coord shallow_hi = static_cast<Coord>(std::min(0.995, chord - 0.002) * static_cast<double>(scale));
  for (std::uint64_t s = seed; s < seed + 1000; ++s) {
    Rng rng(s);
    std::vector<bool> notch(n, false);
    for (int j = 0; j < r; ++j) notch[static_cast<std::size_t>(j) * n / r] = true;
    Ring ring;
    for (int k = 0; k < n; ++k) {
      const Coord angle = k * spacing + rng.uniform(0, spacing / 4);
      const Coord radius = !notch[k] ? scale
                           : shallow ? rng.uniform(shallow_lo, shallow_hi)
                                     : rng.uniform(scale / 2, 4 * scale / 5);
      ring.push_back(circle_point(angle, radius, {0, 0}));
    }
    std::size_t reflex = 0;
    for (int k = 0; k < n; ++k) {
      if (orientation(ring[(k + n - 1) % n], ring[k], ring[(k + 1) % n]) == Sign::Negative) ++reflex;
    }
    if (reflex == static_cast<std::size_t>(r) && PolygonWithHoles::from_rings({ring}).ok()) {
      if (seed_used != nullptr) *seed_used = s;
      return {ring};
    }
  }
  throw InternalError("notched: no polygon with " + std::to_string(r) + " reflex vertices in 1000 seeds");
}

std::vector<Ring> polygon_with_holes(int n_holes, std::uint64_t seed, bool star_outer, Coord scale,
                                     std::uint64_t* seed_used) {
  MSUM_CHECK(n_holes >= 0);
  return with_retry(seed, seed_used, [&](std::uint64_t s) {
    Rng rng(s);
    const Coord g = ceil_sqrt(std::max(n_holes, 1));
    const Coord cell = 100, margin = 30;
    const Coord side = g * cell;
    std::vector<Ring> rings;
    Coord half;
    if (star_outer) {
      // The grid's corners are at distance <= (side / 2 + margin) * sqrt(2) < 1.5 (side / 2 + margin).
      const Coord hs = side / 2 + margin;
      rings.push_back(star_ring(rng, static_cast<int>(std::max<Coord>(5, 2 * g + 3)), {side / 2, side / 2},
                                2 * hs, 24 * hs / 10, 15 * hs / 10, 16 * hs / 10));
      half = 24 * hs / 10;
    } else {
      rings.push_back({{-margin, -margin}, {side + margin, -margin}, {side + margin, side + margin},
                       {-margin, side + margin}});
      half = side / 2 + margin;
    }
    for (int h = 0; h < n_holes; ++h) rings.push_back(cell_hole(rng, {0, 0}, h % g, h / g));
    fit(rings, side / 2, side / 2, half, scale);
    return rings;
  });
}

std::vector<Ring> collinear_comb(int teeth, std::uint64_t seed, Coord scale, std::uint64_t* seed_used) {
  MSUM_CHECK(teeth >= 1);
  return with_retry(seed, seed_used, [&](std::uint64_t s) {
    Rng rng(s);
    const Coord spine = 2 * rng.uniform(2, 4);
    const Coord height = 2 * rng.uniform(6, 14);
    std::vector<Tooth> ts;
    Coord x = 0;
    for (int i = 0; i < teeth; ++i) {
      if (i > 0) x += 2 * rng.uniform(1, 3);
      ts.push_back({x, 2 * rng.uniform(1, 3), height});
      x += ts.back().w;
    }
    const Ring plain = comb_ring(ts, spine);
    // Insert collinear vertices: some random points on the bottom edge, the midpoint of every
    // spine gap and of every other tooth's right side (all lattice points: lengths are even).
    Ring ring{plain[0]};
    std::set<Coord> bottom;
    const Coord extra = rng.uniform(1, 5);
    for (Coord i = 0; i < extra; ++i) bottom.insert(rng.uniform(1, x - 1));
    for (Coord b : bottom) ring.push_back({b, 0});
    for (std::size_t i = 1; i < plain.size(); ++i) {
      const Point a = plain[i];
      const Point b = plain[(i + 1) % plain.size()];
      ring.push_back(a);
      const bool spine_gap = a.y == spine && b.y == spine;
      const bool right_side = a.x == b.x && a.y < b.y && i % 2 == 0;
      if ((spine_gap || right_side) && i + 1 < plain.size()) ring.push_back({(a.x + b.x) / 2, (a.y + b.y) / 2});
    }
    std::vector<Ring> rings{ring};
    const Coord top = spine + height;
    fit(rings, x / 2, top / 2, std::max(x, top) / 2, scale);
    return rings;
  });
}

std::vector<Ring> touching_holes(int n_holes, std::uint64_t seed, Coord scale, std::uint64_t* seed_used) {
  MSUM_CHECK(n_holes >= 1);
  return with_retry(seed, seed_used, [&](std::uint64_t s) {
    Rng rng(s);
    const int free_holes = std::max(0, n_holes - 4);
    const Coord rows = (free_holes + 3) / 4;
    const Coord width = 400, height = 200 + 100 * rows;
    std::vector<Ring> rings{{{0, 0}, {width, 0}, {width, height}, {0, height}}};
    // A: a triangle whose corner is the outer ring's corner (0, 0).
    const Coord a = rng.uniform(8, 20), b = rng.uniform(a + 10, 45);
    rings.push_back({{0, 0}, {a, b}, {b, a}});
    // B: a triangle with a vertex in the middle of the bottom edge.
    if (n_holes >= 2) {
      const Coord xm = rng.uniform(120, 180), u = rng.uniform(10, 30), v = rng.uniform(20, 40);
      rings.push_back({{xm, 0}, {xm - u, v}, {xm + u, v}});
    }
    // C and D: two diamonds touching at one vertex.
    const Point p{rng.uniform(280, 320), rng.uniform(80, 120)};
    if (n_holes >= 3) {
      const Coord sx = rng.uniform(10, 30), sy = rng.uniform(10, 30);
      rings.push_back({p, {p.x - sx, p.y - sy}, {p.x - 2 * sx, p.y}, {p.x - sx, p.y + sy}});
    }
    if (n_holes >= 4) {
      const Coord sx = rng.uniform(10, 30), sy = rng.uniform(10, 30);
      rings.push_back({p, {p.x + sx, p.y + sy}, {p.x + 2 * sx, p.y}, {p.x + sx, p.y - sy}});
    }
    for (int h = 0; h < free_holes; ++h) rings.push_back(cell_hole(rng, {0, 200}, h % 4, h / 4));
    fit(rings, width / 2, height / 2, std::max(width, height) / 2, scale);
    return rings;
  });
}

std::vector<Family> all_families() {
  return {Family::Star,  Family::Comb,      Family::Fork,          Family::Knife,        Family::RandomSimple,
          Family::Holes, Family::StarHoles, Family::CollinearComb, Family::TouchingHoles};
}

std::string to_string(Family family) {
  switch (family) {
    case Family::Star: return "star";
    case Family::Comb: return "comb";
    case Family::Fork: return "fork";
    case Family::Knife: return "knife";
    case Family::RandomSimple: return "random";
    case Family::Holes: return "holes";
    case Family::StarHoles: return "star-holes";
    case Family::CollinearComb: return "collinear-comb";
    case Family::TouchingHoles: return "touching-holes";
  }
  return "?";
}

bool has_holes(Family family) {
  return family == Family::Holes || family == Family::StarHoles || family == Family::TouchingHoles;
}

std::vector<Ring> generate(Family family, int size, std::uint64_t seed, Coord scale, std::uint64_t* seed_used) {
  switch (family) {
    case Family::Star: return star(size, seed, scale, seed_used);
    case Family::Comb: return comb(size, seed, scale, seed_used);
    case Family::Fork: return fork(size, seed, scale, seed_used);
    case Family::Knife: return knife(size, seed, scale, seed_used);
    case Family::RandomSimple: return random_simple(size, seed, scale, seed_used);
    case Family::Holes: return polygon_with_holes(size, seed, false, scale, seed_used);
    case Family::StarHoles: return polygon_with_holes(size, seed, true, scale, seed_used);
    case Family::CollinearComb: return collinear_comb(size, seed, scale, seed_used);
    case Family::TouchingHoles: return touching_holes(size, seed, scale, seed_used);
  }
  throw InternalError("unknown family");
}

namespace {
template <class P, class Less>
std::vector<P> monotone_chain(std::vector<P> pts, Less less) {
  std::sort(pts.begin(), pts.end(), less);
  pts.erase(std::unique(pts.begin(), pts.end(), [&](const P& a, const P& b) { return !less(a, b) && !less(b, a); }),
            pts.end());
  if (pts.size() < 3) return pts;
  std::vector<P> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && orientation(h[k - 2], h[k - 1], pts[i]) != Sign::Positive) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && orientation(h[k - 2], h[k - 1], pts[i]) != Sign::Positive) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}
}  // namespace

Ring convex_hull(std::vector<Point> points) {
  return monotone_chain(std::move(points), [](const Point& a, const Point& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
}

RatRing convex_hull(std::vector<RatPoint> points) { return monotone_chain(std::move(points), RatPointLess{}); }

std::size_t vertex_count(const std::vector<Ring>& rings) {
  std::size_t n = 0;
  for (const Ring& r : rings) n += r.size();
  return n;
}

PolygonSet to_polygon_set(const std::vector<Ring>& rings) {
  return PolygonSet({PolygonWithHoles::from_rings(rings).take()});
}

std::string Case::describe() const {
  std::ostringstream out;
  out << to_string(family) << "(n=" << size << ", seed=" << seed;
  if (seed_used != seed) out << " (used " << seed_used << ")";
  out << ", scale=" << scale << ", " << vertex_count(rings) << " vertices)";
  return out.str();
}

Case make_case(Family family, int size, std::uint64_t seed, Coord scale) {
  Case c{family, size, seed, seed, scale, {}};
  c.rings = generate(family, size, seed, scale, &c.seed_used);
  return c;
}

}  // namespace msum::gen
