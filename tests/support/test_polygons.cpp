// SPDX-License-Identifier: Apache-2.0
// Small hand-made polygons and CGAL's test polygons on the grid, shared by the unit tests.
#include "support/test_polygons.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace msum::testdata {

namespace {

// One token of a CGAL .dat file exactly: an integer, "p/q" or a decimal such as "-0.25".
mpq_class parse_exact(const std::string& token) {
  const std::size_t dot = token.find('.');
  if (dot == std::string::npos) {
    mpq_class v(token, 10);  // base 10: the default base 0 would read "010" as octal
    v.canonicalize();
    return v;
  }
  mpz_class den = 1;
  for (std::size_t i = dot + 1; i < token.size(); ++i) den *= 10;
  mpq_class v(mpz_class(token.substr(0, dot) + token.substr(dot + 1), 10), den);
  v.canonicalize();
  return v;
}

}  // namespace

const std::vector<std::string>& cgal_test_files() {
  static const std::vector<std::string> files = {
      "comb_part1.dat", "comb_part2.dat",  "fork_part1.dat",   "fork_part2.dat", "knife_part1.dat",
      "knife_part2.dat", "random_part1.dat", "random_part2.dat", "star_50_1.dat",  "star_50_2.dat",
      "star_100_1.dat",  "star_100_2.dat",  "mchain_part1.dat", "pwh1.dat",       "pwh2.dat",
      "pwh3.dat",        "deg_square.dat",  "comb_100.dat",     "l_shape.dat",    "small_robot.dat",
      "small_convex_robot.dat",
  };
  return files;
}

std::vector<Ring> load_cgal_test(const std::string& name) {
  const std::string path = std::string(MSUM_TEST_DATA) + "/cgal/test/" + name;
  std::ifstream in(path);
  if (!in.good()) throw std::runtime_error("cannot read " + path);
  const std::vector<std::string> tokens{std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
  std::size_t at = 0;
  std::vector<std::vector<mpq_class>> rings;
  auto read_ring = [&] {
    const int n = std::stoi(tokens.at(at++));
    std::vector<mpq_class> coords;
    for (int i = 0; i < 2 * n; ++i) coords.push_back(parse_exact(tokens.at(at++)));
    rings.push_back(std::move(coords));
  };
  read_ring();
  if (at < tokens.size()) {
    const int holes = std::stoi(tokens.at(at++));
    for (int h = 0; h < holes; ++h) read_ring();
  }
  mpz_class scale = 1;
  auto all_integer = [&] {
    for (const auto& r : rings) {
      for (const mpq_class& c : r) {
        if (mpq_class(c * scale).get_den() != 1) return false;
      }
    }
    return true;
  };
  while (!all_integer()) scale *= 10;
  std::vector<Ring> out;
  for (const auto& r : rings) {
    Ring ring;
    for (std::size_t i = 0; i < r.size(); i += 2) {
      const mpq_class x = r[i] * scale, y = r[i + 1] * scale;
      ring.push_back({x.get_num().get_si(), y.get_num().get_si()});
    }
    out.push_back(std::move(ring));
  }
  return out;
}

std::size_t reflex_count(const PolygonWithHoles& polygon) {
  std::size_t r = 0;
  auto count = [&](const Ring& ring) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      r += orientation(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) == Sign::Negative;
    }
  };
  count(polygon.outer().vertices());
  for (const Polygon& hole : polygon.holes()) count(hole.vertices());
  return r;
}

Ring rect(Coord x0, Coord y0, Coord x1, Coord y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

Ring comb(int teeth, const std::function<Coord(int)>& height) {
  Ring r{{0, 0}, {Coord{4} * teeth - 1, 0}};
  for (int t = teeth - 1; t >= 0; --t) {
    const Coord x = 4 * t, h = height(t);
    r.push_back({x + 3, h});
    r.push_back({x, h});
    if (t > 0) {
      r.push_back({x, 2});
      r.push_back({x - 1, 2});
    }
  }
  return r;
}

Ring comb(int teeth) {
  return comb(teeth, [](int t) { return Coord{5 + (t * 7) % 11}; });
}

std::optional<std::vector<Ring>> near_coordinate_limit(const std::vector<Ring>& rings) {
  Coord extent = 0;
  for (const Ring& ring : rings) {
    for (const Point& p : ring) extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
  }
  if (extent > 21) return std::nullopt;
  std::vector<Ring> scaled = rings;
  for (Ring& ring : scaled) {
    for (Point& p : ring) p = {p.x * 100000000 - 1000000000, p.y * 100000000 - 1000000000};
  }
  return scaled;
}

Location locate_set(const RatPolygonSet& set, const RatPoint& p) {
  Location best = Location::Outside;
  for (const RatPolygonWithHoles& poly : set) {
    Location l = locate(poly.outer, p);
    for (const RatRing& h : poly.holes) {
      const Location lh = locate(h, p);
      if (lh == Location::Inside) l = Location::Outside;
      if (lh == Location::Boundary && l == Location::Inside) l = Location::Boundary;
    }
    if (l == Location::Inside) return l;
    if (l == Location::Boundary) best = l;
  }
  return best;
}

}  // namespace msum::testdata
