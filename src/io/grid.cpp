// SPDX-License-Identifier: Apache-2.0
// Exact mapping of rational input onto the integer grid by a power of ten, with optional snapping.
//
// A coordinate p/q becomes an integer at scale 10^k exactly when q = 2^a 5^b with k >= max(a, b).
// choose_grid takes the smallest such k over all inputs (so P and Q share one grid); with --snap
// and no exact k it takes the largest k <= 9 at which every rounded coordinate is in range.
// Rounding is to the nearest integer, halves away from zero (so it commutes with negation).
//
// map_inputs is the front ends' workflow (DESIGN.md, "Modules"). When choose_grid refuses for
// range, the same scale rules are tried with each input translated by the integer centre of its
// box on the grid (or of all inputs' box, for a common offset): exact, and undone on output. When
// that does not fit either, or no power of ten makes the input exact, the inputs are validated
// as exact rationals (from_rat_rings) for the rational path: nothing representable is refused.
#include <algorithm>

#include "io/read_internal.hpp"

namespace msum {

namespace {

constexpr int kMaxAutoExponent = kMaxAutoScaleExponent;
constexpr int kMaxExplicitExponent = kMaxScaleExponent;

mpz_class power_of_ten(int k) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(k));
  return p;
}

// Nearest integer, halves away from zero.
mpz_class round_nearest(const mpq_class& v) {
  mpq_class a = abs(v) + mpq_class(1, 2);
  mpz_class r;
  mpz_fdiv_q(r.get_mpz_t(), a.get_num_mpz_t(), a.get_den_mpz_t());
  return sgn(v) < 0 ? mpz_class(-r) : r;
}

// The smallest k with v * 10^k an integer, or -1 when the denominator has another prime factor.
int exact_exponent(const mpq_class& v) {
  mpz_class rest = v.get_den(), tmp;
  unsigned long twos = mpz_remove(tmp.get_mpz_t(), rest.get_mpz_t(), mpz_class(2).get_mpz_t());
  unsigned long fives = mpz_remove(rest.get_mpz_t(), tmp.get_mpz_t(), mpz_class(5).get_mpz_t());
  if (rest != 1) return -1;
  unsigned long k = std::max(twos, fives);
  return k > 1000000 ? 1000000 : static_cast<int>(k);
}

struct CoordRef {
  const ParsedInput* input = nullptr;
  int polygon = -1, ring = -1, vertex = -1;
  int axis = 0;  // 0 = x, 1 = y
  mpq_class value;
};

Error coord_error(ErrorCode code, const CoordRef& c, const std::string& what) {
  return detail::read_error(c.input->file,
                            std::string(c.axis == 0 ? "x" : "y") + " coordinate " + c.value.get_str() + " " + what,
                            c.polygon, c.ring, c.vertex, code);
}

template <class Visit>
void for_each_coordinate(const std::vector<const ParsedInput*>& inputs, Visit&& visit) {
  for (const ParsedInput* in : inputs) {
    for (std::size_t p = 0; p < in->polygons.size(); ++p) {
      for (std::size_t r = 0; r < in->polygons[p].size(); ++r) {
        const RatRing& ring = in->polygons[p][r];
        for (std::size_t v = 0; v < ring.size(); ++v) {
          for (int axis = 0; axis < 2; ++axis) {
            visit(CoordRef{in, static_cast<int>(p), static_cast<int>(r), static_cast<int>(v), axis,
                           axis == 0 ? ring[v].x() : ring[v].y()});
          }
        }
      }
    }
  }
}

bool in_range(const mpz_class& v) { return abs(v) <= mpz_class(static_cast<long>(kMaxAbsCoord)); }

std::string range_text() { return "[-" + std::to_string(kMaxAbsCoord) + ", " + std::to_string(kMaxAbsCoord) + "]"; }

// Fills moved_vertices and max_moved for rounding at scale 10^k.
void measure_snap(const std::vector<const ParsedInput*>& inputs, int k, GridMapping& m) {
  const mpz_class scale = power_of_ten(k);
  m.moved_vertices = 0;
  m.max_moved = 0;
  for (const ParsedInput* in : inputs) {
    for (const auto& polygon : in->polygons) {
      for (const RatRing& ring : polygon) {
        for (const RatPoint& p : ring) {
          bool moved = false;
          for (const mpq_class& c : {p.x(), p.y()}) {
            mpq_class scaled = c * scale;
            if (scaled.get_den() == 1) continue;
            moved = true;
            mpq_class d = abs(mpq_class(round_nearest(scaled), scale) - c);
            if (d > m.max_moved) m.max_moved = d;
          }
          m.moved_vertices += moved;
        }
      }
    }
  }
  m.max_moved.canonicalize();
  m.snapped = m.moved_vertices > 0;
}

}  // namespace

Result<GridMapping> choose_grid(const std::vector<const ParsedInput*>& inputs, const GridOptions& options) {
  // One pass: the largest |coordinate|, the exponent each coordinate needs, the first one that
  // no power of ten makes exact.
  std::optional<CoordRef> largest, neediest, hopeless;
  int need = 0;
  for_each_coordinate(inputs, [&](const CoordRef& c) {
    if (!largest || abs(c.value) > abs(largest->value)) largest = c;
    int k = exact_exponent(c.value);
    if (k < 0) {
      if (!hopeless) hopeless = c;
    } else if (k > need) {
      need = k;
      neediest = c;
    }
  });
  GridMapping m;
  if (!largest) {  // nothing to map
    m.scale_exponent = options.scale_exponent.value_or(0);
    return m;
  }
  // Rounding is monotone, so the largest |coordinate| decides the range at every scale.
  auto fits = [&](int k) { return in_range(round_nearest(largest->value * power_of_ten(k))); };
  auto out_of_range = [&](int k, const std::string& why) {
    mpq_class scaled = largest->value * power_of_ten(k);
    return coord_error(ErrorCode::OutOfRange, *largest,
                       "is " + (scaled.get_den() == 1 ? scaled.get_str() : mpq_class(round_nearest(scaled)).get_str()) +
                           " at scale 10^" + std::to_string(k) + ", outside the exact range " + range_text() + why);
  };

  if (options.scale_exponent) {
    const int k = *options.scale_exponent;
    if (k < 0 || k > kMaxExplicitExponent) {
      return detail::read_error("", "scale exponent " + std::to_string(k) + " is outside 0.." +
                                        std::to_string(kMaxExplicitExponent),
                                -1, -1, -1, ErrorCode::Unsupported);
    }
    m.scale_exponent = k;
    if (!options.snap) {
      const CoordRef* off = hopeless ? &*hopeless : (need > k ? &*neediest : nullptr);
      if (off) {
        return coord_error(ErrorCode::Inexact, *off,
                           "is not a multiple of 10^-" + std::to_string(k) +
                               ", so scale 10^" + std::to_string(k) + " does not map it onto the grid; use --snap to round");
      }
    }
    if (!fits(k)) return out_of_range(k, "; choose a smaller --scale");
    if (options.snap) measure_snap(inputs, k, m);
    return m;
  }

  if (!hopeless && need <= kMaxAutoExponent) {
    if (fits(need)) {
      m.scale_exponent = need;
      return m;
    }
    if (!options.snap) {
      // --snap helps only when some coarser grid holds the largest coordinate (rounding is monotone,
      // so scale 10^0 is the test); otherwise the input is too large at every scale.
      std::string why;
      if (need > 0) {
        why = " (scale 10^" + std::to_string(need) + " is what makes every coordinate exact; " +
              (fits(0) ? "--snap would round to a coarser grid)" : "it is outside the range even unscaled)");
      }
      return out_of_range(need, why);
    }
  } else if (!options.snap) {
    if (hopeless) {
      return coord_error(ErrorCode::Inexact, *hopeless,
                         "is not a decimal: its denominator has a prime factor other than 2 and 5, so no power of ten "
                         "maps it onto the integer grid; use --snap to round");
    }
    return coord_error(ErrorCode::Inexact, *neediest,
                       "needs scale 10^" + std::to_string(need) + " to be an integer, beyond the largest automatic scale 10^" +
                           std::to_string(kMaxAutoExponent) + "; use --snap to round or --scale to choose");
  }
  // Snapping: the finest scale at which every rounded coordinate is in range.
  for (int k = kMaxAutoExponent; k >= 0; --k) {
    if (!fits(k)) continue;
    m.scale_exponent = k;
    measure_snap(inputs, k, m);
    return m;
  }
  return out_of_range(0, " even without scaling");
}

namespace {

/// The rings of polygon `p` of `input` at scale 10^k (rounded when `snapped`), or the coordinate
/// that does not map.
Result<std::vector<Ring>> grid_rings(const ParsedInput& input, std::size_t p, int k, bool snapped,
                                     const mpz_class* offset = nullptr) {
  const mpz_class scale = power_of_ten(k);
  std::vector<Ring> rings;
  for (std::size_t r = 0; r < input.polygons[p].size(); ++r) {
    const RatRing& ring = input.polygons[p][r];
    Ring grid;
    grid.reserve(ring.size());
    for (std::size_t v = 0; v < ring.size(); ++v) {
      Coord xy[2];
      for (int axis = 0; axis < 2; ++axis) {
        CoordRef c{&input, static_cast<int>(p), static_cast<int>(r), static_cast<int>(v), axis,
                   axis == 0 ? ring[v].x() : ring[v].y()};
        mpq_class scaled = c.value * scale;
        mpz_class value;
        if (scaled.get_den() == 1) {
          value = scaled.get_num();
        } else if (snapped) {
          value = round_nearest(scaled);
        } else {
          return coord_error(ErrorCode::Inexact, c,
                             "is not a multiple of 10^-" + std::to_string(k) + " (the grid was chosen without this input)");
        }
        if (offset) value -= offset[axis];
        if (!in_range(value)) {
          return coord_error(ErrorCode::OutOfRange, c,
                             "is " + value.get_str() + " at scale 10^" + std::to_string(k) + ", outside the exact range " +
                                 range_text());
        }
        xy[axis] = value.get_si();
      }
      grid.push_back({xy[0], xy[1]});
    }
    rings.push_back(std::move(grid));
  }
  return rings;
}

/// The smallest k >= 0 at which every coordinate of polygon `p` is an integer (all are decimals
/// here: the common grid is exact).
int own_exponent(const ParsedInput& input, std::size_t p) {
  int k = 0;
  for (const RatRing& ring : input.polygons[p])
    for (const RatPoint& v : ring) k = std::max({k, exact_exponent(v.x()), exact_exponent(v.y())});
  return k;
}

// Rings written closed, as WKT and GeoJSON write them, fail as a zero-length edge in .dat: say so.
void add_closed_dat_ring_hint(const ParsedInput& input, std::size_t p, Error& e) {
  if (input.format != ".dat" || e.ring < 0 || static_cast<std::size_t>(e.ring) >= input.polygons[p].size()) return;
  const RatRing& ring = input.polygons[p][static_cast<std::size_t>(e.ring)];
  if (ring.size() >= 2 && ring.front() == ring.back()) {
    e.message += "; note that .dat rings are not closed (the edge back to the first vertex is implied): "
                 "drop the last vertex, which repeats the first";
  }
}

/// The validation error of polygon `p`, told on the grid of that polygon alone. The common grid
/// may be finer because of the other input; its coordinates (10^k times this file's) and a note
/// about a scale this file never asked for would only confuse. Scaling by a power of ten changes
/// no orientation, so the same defect is found at the same indices.
Error invalid_polygon(const ParsedInput& input, std::size_t p, const GridMapping& mapping, Error e) {
  int k = mapping.scale_exponent;
  if (!mapping.snapped && k > 0) {
    int own = own_exponent(input, p);
    if (own < k) {
      auto rings = grid_rings(input, p, own, false);
      if (rings) {
        Result<PolygonWithHoles> again = PolygonWithHoles::from_rings(std::move(rings).value());
        if (!again) {
          e = again.error();
          k = own;
        }
      }
    }
  }
  e.file = input.file;
  e.polygon = static_cast<int>(p);
  add_closed_dat_ring_hint(input, p, e);
  if (k > 0) {
    e.message += " (grid coordinates: input multiplied by 10^" + std::to_string(k) + (mapping.snapped ? ", rounded" : "") +
                 ")";
  } else if (mapping.snapped) {
    e.message += " (after rounding to the grid)";
  }
  return e;
}

}  // namespace

Result<PolygonSet> to_polygon_set(const ParsedInput& input, const GridMapping& mapping) {
  if (!input.points.empty()) return detail::read_error(input.file, "a point or a segment (an operand without interior) is only summed with a polygon set (msum sum)", -1, -1, -1, ErrorCode::Unsupported);
  if (input.polygons.empty()) return detail::read_error(input.file, "no polygon in the input", -1, -1, -1, ErrorCode::EmptyRing);
  std::vector<PolygonWithHoles> out;
  out.reserve(input.polygons.size());
  for (std::size_t p = 0; p < input.polygons.size(); ++p) {
    auto rings = grid_rings(input, p, mapping.scale_exponent, mapping.snapped);
    if (!rings) return rings.error();
    Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(std::move(rings).value());
    if (!polygon) return invalid_polygon(input, p, mapping, polygon.error());
    out.push_back(std::move(polygon).value());
  }
  return PolygonSet(std::move(out));
}

RatRing unscale(RatRing ring, int scale_exponent) {
  if (scale_exponent == 0) return ring;
  const mpz_class scale = power_of_ten(scale_exponent);
  for (RatPoint& p : ring) p = RatPoint(mpq_class(p.x() / scale), mpq_class(p.y() / scale));
  return ring;
}

TightSet unscale(TightSet tight, int scale_exponent) {
  tight.points = unscale(std::move(tight.points), scale_exponent);
  for (auto& [a, b] : tight.segments) {
    RatRing ends = unscale(RatRing{a, b}, scale_exponent);
    a = ends[0];
    b = ends[1];
  }
  return tight;
}

std::vector<RatPolygonWithHoles> unscale(std::vector<RatPolygonWithHoles> polygons, int scale_exponent) {
  if (scale_exponent == 0) return polygons;
  for (RatPolygonWithHoles& p : polygons) {
    p.outer = unscale(std::move(p.outer), scale_exponent);
    for (RatRing& h : p.holes) h = unscale(std::move(h), scale_exponent);
  }
  return polygons;
}

// ---- map_inputs -----------------------------------------------------------------------------

namespace {

// The validation error of polygon `p` told in input units: validation is invariant under the
// exact scale and translation, so the rational checks find the same defect at the same indices.
// Falls back to `grid_error` when only rounding (--snap) made the polygon invalid.
Error invalid_in_input_units(const ParsedInput& input, std::size_t p, Error grid_error, const std::string& grid_note) {
  Result<RatPolygonWithHoles> exact = from_rat_rings(input.polygons[p]);
  Error e = exact ? std::move(grid_error) : exact.error();
  if (exact) e.message += grid_note;
  e.file = input.file;
  e.polygon = static_cast<int>(p);
  add_closed_dat_ring_hint(input, p, e);
  return e;
}

// Integer offsets (per input, or one for all) that centre the inputs' boxes at scale 10^k
// (rounded when `snap`), if every translated coordinate is then in range.
std::optional<std::vector<RatPoint>> centre_offsets(const std::vector<const ParsedInput*>& inputs, int k, bool snap,
                                                    bool common) {
  const mpz_class scale = power_of_ten(k);
  const mpz_class bound(static_cast<long>(kMaxAbsCoord));
  struct Box {
    std::optional<mpz_class> lo[2], hi[2];
  };
  std::vector<Box> boxes(common ? 1 : inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    Box& b = boxes[common ? 0 : i];
    for (const auto& polygon : inputs[i]->polygons) {
      for (const RatRing& ring : polygon) {
        for (const RatPoint& v : ring) {
          const mpq_class c[2] = {v.x(), v.y()};
          for (int a = 0; a < 2; ++a) {
            mpq_class scaled = c[a] * scale;
            mpz_class g = scaled.get_den() == 1 ? mpz_class(scaled.get_num()) : round_nearest(scaled);
            if (scaled.get_den() != 1 && !snap) return std::nullopt;
            if (!b.lo[a] || g < *b.lo[a]) b.lo[a] = g;
            if (!b.hi[a] || g > *b.hi[a]) b.hi[a] = g;
          }
        }
      }
    }
  }
  std::vector<RatPoint> offsets;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const Box& b = boxes[common ? 0 : i];
    if (!b.lo[0]) {
      offsets.emplace_back(Point{0, 0});
      continue;
    }
    mpz_class mid[2];
    for (int a = 0; a < 2; ++a) {
      mpz_class sum = *b.lo[a] + *b.hi[a];
      mpz_fdiv_q_2exp(mid[a].get_mpz_t(), sum.get_mpz_t(), 1);
      if (*b.hi[a] - mid[a] > bound || mid[a] - *b.lo[a] > bound) return std::nullopt;
    }
    offsets.emplace_back(mpq_class(mid[0]), mpq_class(mid[1]));
  }
  return offsets;
}

// The translated grid: the scale choose_grid would use, with offsets. Exactness first: the
// exact scale (given or the smallest automatic one); with --snap, then the finest scale that fits.
std::optional<std::pair<GridMapping, std::vector<RatPoint>>> translated_grid(
    const std::vector<const ParsedInput*>& inputs, const GridOptions& options, bool common) {
  bool hopeless = false;
  int need = 0;
  for_each_coordinate(inputs, [&](const CoordRef& c) {
    int k = exact_exponent(c.value);
    if (k < 0) hopeless = true;
    need = std::max(need, k);
  });
  std::vector<int> exact_candidates, snap_candidates;
  if (options.scale_exponent) {
    if (!hopeless && need <= *options.scale_exponent) exact_candidates.push_back(*options.scale_exponent);
    if (options.snap) snap_candidates.push_back(*options.scale_exponent);
  } else {
    if (!hopeless && need <= kMaxAutoExponent) exact_candidates.push_back(need);
    if (options.snap)
      for (int k = kMaxAutoExponent; k >= 0; --k) snap_candidates.push_back(k);
  }
  for (int k : exact_candidates) {
    if (auto offsets = centre_offsets(inputs, k, false, common)) {
      GridMapping m;
      m.scale_exponent = k;
      return std::pair{m, std::move(*offsets)};
    }
  }
  for (int k : snap_candidates) {
    if (auto offsets = centre_offsets(inputs, k, true, common)) {
      GridMapping m;
      m.scale_exponent = k;
      measure_snap(inputs, k, m);
      return std::pair{m, std::move(*offsets)};
    }
  }
  return std::nullopt;
}

mpz_class integer_of(const mpq_class& v) {
  MSUM_CHECK(v.get_den() == 1);
  return v.get_num();
}

}  // namespace

bool InputMapping::translated() const {
  return std::any_of(offsets.begin(), offsets.end(), [](const RatPoint& o) { return sgn(o.x()) != 0 || sgn(o.y()) != 0; });
}

Result<InputMapping> map_inputs(const std::vector<const ParsedInput*>& inputs, const InputMappingOptions& options) {
  InputMapping out;
  for (const ParsedInput* in : inputs) {
    if (!in->points.empty()) return detail::read_error(in->file, "a point or a segment (an operand without interior) is only summed with a polygon set (msum sum)", -1, -1, -1, ErrorCode::Unsupported);
    if (in->polygons.empty()) return detail::read_error(in->file, "no polygon in the input", -1, -1, -1, ErrorCode::EmptyRing);
  }
  Result<GridMapping> grid = choose_grid(inputs, options.grid);
  if (grid) {
    out.grid = grid.value();
    out.offsets.assign(inputs.size(), RatPoint(Point{0, 0}));
    for (const ParsedInput* in : inputs) {
      Result<PolygonSet> set = to_polygon_set(*in, out.grid);
      if (!set) return set.error();
      out.sets.push_back(std::move(set).value());
    }
    return out;
  }
  const Error& refusal = grid.error();
  if (refusal.code != ErrorCode::OutOfRange && refusal.code != ErrorCode::Inexact) return refusal;

  if (auto translated = translated_grid(inputs, options.grid, options.common_offset)) {
    out.grid = translated->first;
    out.offsets = std::move(translated->second);
    const int k = out.grid.scale_exponent;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const ParsedInput& in = *inputs[i];
      const mpz_class offset[2] = {integer_of(out.offsets[i].x()), integer_of(out.offsets[i].y())};
      const std::string note = " (grid coordinates: input multiplied by 10^" + std::to_string(k) +
                               (out.grid.snapped ? ", rounded" : "") + ", then translated by (" +
                               mpz_class(-offset[0]).get_str() + ", " + mpz_class(-offset[1]).get_str() + "))";
      std::vector<PolygonWithHoles> polygons;
      for (std::size_t p = 0; p < in.polygons.size(); ++p) {
        auto rings = grid_rings(in, p, k, out.grid.snapped, offset);
        MSUM_CHECK(rings.ok());  // centre_offsets checked every coordinate
        Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(std::move(rings).value());
        if (!polygon) return invalid_in_input_units(in, p, polygon.error(), note);
        polygons.push_back(std::move(polygon).value());
      }
      out.sets.emplace_back(std::move(polygons));
    }
    return out;
  }
  if (options.require_grid) return refusal;

  out.path = SumPath::Rational;
  out.reason = refusal.describe();
  for (const ParsedInput* in : inputs) {
    RatPolygonSet set;
    for (std::size_t p = 0; p < in->polygons.size(); ++p) {
      Result<RatPolygonWithHoles> polygon = from_rat_rings(in->polygons[p]);
      if (!polygon) return invalid_in_input_units(*in, p, polygon.error(), "");
      set.push_back(std::move(polygon).value());
    }
    out.exact.push_back(std::move(set));
  }
  return out;
}

namespace {

// (v + offset) / scale; without a scale or an offset (integer inputs at their origin, the common
// case) nothing is computed at all.
void to_input_units(RatPoint& v, const RatPoint& offset, bool has_offset, int scale_exponent, const mpz_class& scale) {
  if (has_offset) v = v + offset;
  if (scale_exponent != 0) v = RatPoint(mpq_class(v.x() / scale), mpq_class(v.y() / scale));
}

}  // namespace

RatPoint UnitMap::operator()(const RatPoint& v) const {
  RatPoint out = v;
  to_input_units(out, offset, offset != RatPoint(), scale_exponent, power_of_ten(scale_exponent));
  return out;
}

RatRing UnitMap::operator()(RatRing ring) const {
  const bool has_offset = offset != RatPoint();
  if (!has_offset && scale_exponent == 0) return ring;
  const mpz_class scale = power_of_ten(scale_exponent);
  for (RatPoint& v : ring) to_input_units(v, offset, has_offset, scale_exponent, scale);
  return ring;
}

std::vector<RatRing> UnitMap::operator()(std::vector<RatRing> rings) const {
  for (RatRing& r : rings) r = (*this)(std::move(r));
  return rings;
}

RatPolygonSet UnitMap::operator()(RatPolygonSet set) const {
  for (RatPolygonWithHoles& p : set) {
    p.outer = (*this)(std::move(p.outer));
    for (RatRing& h : p.holes) h = (*this)(std::move(h));
  }
  return set;
}

PointsAndSegments UnitMap::operator()(PointsAndSegments set) const {
  set.points = (*this)(std::move(set.points));
  set.segments = (*this)(std::move(set.segments));
  return set;
}

std::vector<std::pair<RatPoint, RatPoint>> UnitMap::operator()(std::vector<std::pair<RatPoint, RatPoint>> edges) const {
  for (auto& [a, b] : edges) {
    a = (*this)(a);
    b = (*this)(b);
  }
  return edges;
}

UnitMap input_units(const InputMapping& m, std::size_t input) {
  UnitMap u;
  if (m.path == SumPath::Rational) return u;
  u.scale_exponent = m.grid.scale_exponent;
  if (input < m.offsets.size()) u.offset = m.offsets[input];
  return u;
}

UnitMap sum_units(const InputMapping& m) {
  UnitMap u = input_units(m, 0);
  if (m.path == SumPath::Grid && m.offsets.size() > 1) u.offset = u.offset + m.offsets[1];
  return u;
}

RatPolygonSet input_polygons(const InputMapping& m, std::size_t input) {
  if (m.path == SumPath::Rational) return m.exact[input];
  RatPolygonSet set;
  for (const PolygonWithHoles& p : m.sets[input].polygons()) set.push_back(to_rat(p));
  return input_units(m, input)(std::move(set));
}

std::size_t input_vertex_count(const InputMapping& m, std::size_t input) {
  if (m.path == SumPath::Grid) return m.sets[input].vertex_count();
  std::size_t n = 0;
  for (const RatPolygonWithHoles& p : m.exact[input]) {
    n += p.outer.size();
    for (const RatRing& h : p.holes) n += h.size();
  }
  return n;
}

std::size_t input_hole_count(const InputMapping& m, std::size_t input) {
  std::size_t n = 0;
  if (m.path == SumPath::Grid) {
    for (const PolygonWithHoles& p : m.sets[input].polygons()) n += p.holes().size();
  } else {
    for (const RatPolygonWithHoles& p : m.exact[input]) n += p.holes.size();
  }
  return n;
}

Result<SumResult> sum_inputs(const InputMapping& m, const SumOptions& options) {
  MSUM_CHECK(m.path == SumPath::Rational ? m.exact.size() >= 2 : m.sets.size() >= 2);
  if (m.path == SumPath::Rational) return minkowski_sum(m.exact[0], m.exact[1], options);
  if (options.force_rational) return minkowski_sum(input_polygons(m, 0), input_polygons(m, 1), options);
  Result<SumResult> r = minkowski_sum(m.sets[0], m.sets[1], options);
  if (!r) return r;
  SumResult& s = r.value();
  const UnitMap sum = sum_units(m);
  s.polygons = sum(std::move(s.polygons));
  s.tight = sum(std::move(s.tight));
  s.arrangement_edges = sum(std::move(s.arrangement_edges));
  s.pieces_p = input_units(m, 0)(std::move(s.pieces_p));
  s.pieces_q = input_units(m, 1)(std::move(s.pieces_q));
  return r;
}

BooleanOperands boolean_operands(const InputMapping& m) {
  if (m.path == SumPath::Rational) return {m.exact[0], m.exact[1]};
  MSUM_CHECK(m.offsets.size() >= 2 && m.offsets[0] == m.offsets[1]);
  BooleanOperands out;
  for (const PolygonWithHoles& p : m.sets[0].polygons()) out.a.push_back(to_rat(p));
  for (const PolygonWithHoles& p : m.sets[1].polygons()) out.b.push_back(to_rat(p));
  return out;
}

BooleanResult boolean_in_input_units(BooleanResult r, const InputMapping& m) {
  if (m.path == SumPath::Rational) return r;
  const UnitMap units = input_units(m, 0);
  r.polygons = units(std::move(r.polygons));
  r.degenerate = units(std::move(r.degenerate));
  return r;
}

BooleanResult boolean_inputs(const InputMapping& m, BooleanOp op) {
  const BooleanOperands operands = boolean_operands(m);
  return boolean_in_input_units(boolean_operation(operands.a, operands.b, op), m);
}

}  // namespace msum
