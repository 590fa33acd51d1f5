// SPDX-License-Identifier: Apache-2.0
// Exact mapping of rational input onto the integer grid by a power of ten, with optional snapping.
//
// A coordinate p/q becomes an integer at scale 10^k exactly when q = 2^a 5^b with k >= max(a, b).
// choose_grid takes the smallest such k over all inputs (so P and Q share one grid); with --snap
// and no exact k it takes the largest k <= 9 at which every rounded coordinate is in range.
// Rounding is to the nearest integer, halves away from zero (so it commutes with negation).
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
      return out_of_range(need, need == 0 ? std::string()
                                          : " (scale 10^" + std::to_string(need) +
                                                " is what makes every coordinate exact; --snap would choose a coarser grid)");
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

Result<PolygonSet> to_polygon_set(const ParsedInput& input, const GridMapping& mapping) {
  if (input.polygons.empty()) return detail::read_error(input.file, "no polygon in the input", -1, -1, -1, ErrorCode::EmptyRing);
  const mpz_class scale = power_of_ten(mapping.scale_exponent);
  std::vector<PolygonWithHoles> out;
  out.reserve(input.polygons.size());
  for (std::size_t p = 0; p < input.polygons.size(); ++p) {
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
          } else if (mapping.snapped) {
            value = round_nearest(scaled);
          } else {
            return coord_error(ErrorCode::Inexact, c,
                               "is not a multiple of 10^-" + std::to_string(mapping.scale_exponent) +
                                   " (the grid was chosen without this input)");
          }
          if (!in_range(value)) {
            return coord_error(ErrorCode::OutOfRange, c,
                               "is " + value.get_str() + " at scale 10^" + std::to_string(mapping.scale_exponent) +
                                   ", outside the exact range " + range_text());
          }
          xy[axis] = value.get_si();
        }
        grid.push_back({xy[0], xy[1]});
      }
      rings.push_back(std::move(grid));
    }
    Result<PolygonWithHoles> polygon = PolygonWithHoles::from_rings(std::move(rings));
    if (!polygon) {
      Error e = polygon.error();
      e.file = input.file;
      e.polygon = static_cast<int>(p);
      if (mapping.scale_exponent > 0) {
        e.message += " (grid coordinates: input multiplied by 10^" + std::to_string(mapping.scale_exponent) +
                     (mapping.snapped ? ", rounded" : "") + ")";
      } else if (mapping.snapped) {
        e.message += " (after rounding to the grid)";
      }
      return e;
    }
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

}  // namespace msum
