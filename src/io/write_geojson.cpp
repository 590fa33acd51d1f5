// SPDX-License-Identifier: Apache-2.0
// GeoJSON writer: a FeatureCollection with one MultiPolygon feature, doubles (RFC 7946 winding).
#include "msum/io.hpp"

namespace msum {

namespace {

void append_ring(std::string& out, const RatRing& ring) {
  out += '[';
  for (std::size_t i = 0; i <= ring.size(); ++i) {  // GeoJSON rings are closed explicitly
    const RatPoint& v = ring[i % ring.size()];
    if (i > 0) out += ',';
    out += '[';
    out += to_double_string(v.x());
    out += ',';
    out += to_double_string(v.y());
    out += ']';
  }
  out += ']';
}

}  // namespace

std::string write_geojson(const std::vector<RatPolygonWithHoles>& polygons) {
  std::string out =
      "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{},"
      "\"geometry\":{\"type\":\"MultiPolygon\",\"coordinates\":[";
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    out += i > 0 ? ",\n[" : "\n[";
    append_ring(out, polygons[i].outer);
    for (const RatRing& h : polygons[i].holes) {
      out += ',';
      append_ring(out, h);
    }
    out += ']';
  }
  out += "]}}]}\n";
  return out;
}

}  // namespace msum
