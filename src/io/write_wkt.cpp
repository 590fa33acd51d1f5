// SPDX-License-Identifier: Apache-2.0
// WKT writer: one MULTIPOLYGON with closed rings, coordinates as round-trip doubles (for viewing).
#include "msum/io.hpp"

namespace msum {

namespace {

void append_ring(std::string& out, const RatRing& ring) {
  out += '(';
  for (std::size_t i = 0; i <= ring.size(); ++i) {  // WKT repeats the first vertex at the end
    const RatPoint& v = ring[i % ring.size()];
    if (i > 0) out += ", ";
    out += to_double_string(v.x());
    out += ' ';
    out += to_double_string(v.y());
  }
  out += ')';
}

}  // namespace

std::string write_wkt(const std::vector<RatPolygonWithHoles>& polygons) {
  if (polygons.empty()) return "MULTIPOLYGON EMPTY\n";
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
  out += ")\n";
  return out;
}

}  // namespace msum
