// SPDX-License-Identifier: Apache-2.0
// WKT writer: a MULTIPOLYGON with closed rings, coordinates as round-trip doubles (for viewing);
// with a tight set, a GEOMETRYCOLLECTION of the MULTIPOLYGON and one POINT / LINESTRING per member.
#include "msum/io.hpp"

namespace msum {

namespace {

void append_xy(std::string& out, const RatPoint& v) {
  out += to_double_string(v.x());
  out += ' ';
  out += to_double_string(v.y());
}

void append_ring(std::string& out, const RatRing& ring) {
  out += '(';
  for (std::size_t i = 0; i <= ring.size(); ++i) {  // WKT repeats the first vertex at the end
    if (i > 0) out += ", ";
    append_xy(out, ring[i % ring.size()]);
  }
  out += ')';
}

std::string multipolygon(const std::vector<RatPolygonWithHoles>& polygons) {
  if (polygons.empty()) return "MULTIPOLYGON EMPTY";
  std::string out = "MULTIPOLYGON (";
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    if (i > 0) out += ", ";
    out += '(';
    append_ring(out, polygons[i].outer);
    for (const RatRing& h : polygons[i].holes) {
      out += ", ";
      append_ring(out, h);
    }
    out += ')';
  }
  out += ')';
  return out;
}

}  // namespace

std::string write_wkt(const std::vector<RatPolygonWithHoles>& polygons, const TightSet* tight) {
  if (tight == nullptr) return multipolygon(polygons) + "\n";
  std::string out = "GEOMETRYCOLLECTION (" + multipolygon(polygons);
  for (const RatPoint& p : tight->points) {
    out += ", POINT (";
    append_xy(out, p);
    out += ')';
  }
  for (const auto& [a, b] : tight->segments) {
    out += ", LINESTRING (";
    append_xy(out, a);
    out += ", ";
    append_xy(out, b);
    out += ')';
  }
  out += ")\n";
  return out;
}

}  // namespace msum
