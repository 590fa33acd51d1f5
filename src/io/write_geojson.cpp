// SPDX-License-Identifier: Apache-2.0
// GeoJSON writer: a FeatureCollection with one MultiPolygon feature, doubles (RFC 7946 winding);
// with a tight set, one Point or LineString feature per member, marked "msum:tight": true.
#include "msum/io.hpp"

namespace msum {

namespace {

void append_position(std::string& out, const RatPoint& v) {
  out += '[';
  out += to_double_string(v.x());
  out += ',';
  out += to_double_string(v.y());
  out += ']';
}

void append_ring(std::string& out, const RatRing& ring) {
  out += '[';
  for (std::size_t i = 0; i <= ring.size(); ++i) {  // GeoJSON rings are closed explicitly
    if (i > 0) out += ',';
    append_position(out, ring[i % ring.size()]);
  }
  out += ']';
}

constexpr const char* kTightFeature = ",\n{\"type\":\"Feature\",\"properties\":{\"msum:tight\":true},\"geometry\":";

}  // namespace

std::string write_geojson(const std::vector<RatPolygonWithHoles>& polygons, const TightSet* tight) {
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
  out += "]}}";
  if (tight != nullptr) {
    for (const RatPoint& p : tight->points) {
      out += kTightFeature;
      out += "{\"type\":\"Point\",\"coordinates\":";
      append_position(out, p);
      out += "}}";
    }
    for (const auto& [a, b] : tight->segments) {
      out += kTightFeature;
      out += "{\"type\":\"LineString\",\"coordinates\":[";
      append_position(out, a);
      out += ',';
      append_position(out, b);
      out += "]}}";
    }
  }
  out += "]}\n";
  return out;
}

}  // namespace msum
