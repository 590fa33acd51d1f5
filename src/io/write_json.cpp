// SPDX-License-Identifier: Apache-2.0
// Exact JSON writers: polygons (and decomposition pieces) with coordinates as "p/q" strings.
#include <type_traits>

#include "io/json_out.hpp"
#include "msum/io.hpp"

namespace msum {

namespace detail {

void append_ring(std::string& out, const RatRing& ring) {
  out += '[';
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (i > 0) out += ',';
    out += "[\"" + to_exact_string(ring[i].x()) + "\",\"" + to_exact_string(ring[i].y()) + "\"]";
  }
  out += ']';
}

void append_polygon(std::string& out, const RatPolygonWithHoles& p) {
  out += "{\"outer\":";
  append_ring(out, p.outer);
  out += ",\"holes\":[";
  for (std::size_t i = 0; i < p.holes.size(); ++i) {
    if (i > 0) out += ',';
    append_ring(out, p.holes[i]);
  }
  out += "]}";
}

void append_point(std::string& out, const RatPoint& p) {
  out += "[\"" + to_exact_string(p.x()) + "\",\"" + to_exact_string(p.y()) + "\"]";
}

void append_tight_object(std::string& out, const TightSet& t) {
  out += "{\"points\": [";
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    if (i > 0) out += ',';
    append_point(out, t.points[i]);
  }
  out += "], \"segments\": [";
  for (std::size_t i = 0; i < t.segments.size(); ++i) {
    if (i > 0) out += ',';
    out += '[';
    append_point(out, t.segments[i].first);
    out += ',';
    append_point(out, t.segments[i].second);
    out += ']';
  }
  out += "]}";
}

void append_tight(std::string& out, const TightSet& t) {
  out += ",\n  \"tight\": ";
  append_tight_object(out, t);
}

}  // namespace detail

namespace {

using detail::append_point;
using detail::append_polygon;
using detail::append_ring;
using detail::append_tight;

// Appends `"key":value` for a count, after a comma unless it is the first field.
void field(std::string& out, const char* key, std::uint64_t value, bool first = false) {
  out += first ? "\n    \"" : ",\n    \"";
  out += key;
  out += "\": " + std::to_string(value);
}

void field(std::string& out, const char* key, double value) {
  out += ",\n    \"";
  out += key;
  out += "\": " + to_double_string(value);
}

void append_stats(std::string& out, const SumStats& s) {
  out += ",\n  \"stats\": {";
  bool first = true;
  visit_stats(s, [&](const char* key, const auto& value) {
    using V = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<V, double>) {
      out += first ? "\n    \"" : ",\n    \"";
      out += key;
      out += "\": " + to_double_string(value);
    } else if constexpr (std::is_arithmetic_v<V>) {
      field(out, key, static_cast<std::uint64_t>(value), first);
    } else {
      out += first ? "\n    \"" : ",\n    \"";
      out += key;
      out += "\": \"" + std::string(value) + "\"";
    }
    first = false;
  });
  out += "\n  }";
}

void append_metrics(std::string& out, const DecompositionMetrics& m) {
  out += ",\n  \"metrics\": {";
  field(out, "pieces", m.pieces, true);
  field(out, "reflex_vertices", m.reflex_vertices);
  field(out, "steiner_points", m.steiner_points);
  field(out, "chords", m.chords);
  field(out, "max_piece_size", m.max_piece_size);
  field(out, "degree_squares", m.degree_squares);
  field(out, "max_degree", m.max_degree);
  field(out, "chord_length", m.chord_length);
  field(out, "milliseconds", m.milliseconds);
  out += "\n  }";
}

}  // namespace

std::string write_json(const std::vector<RatPolygonWithHoles>& polygons, const SumStats* stats, const TightSet* tight) {
  std::string out = "{\n  \"polygons\": [";
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    out += i > 0 ? ",\n    " : "\n    ";
    append_polygon(out, polygons[i]);
  }
  out += polygons.empty() ? "]" : "\n  ]";
  out += ",\n  \"area\": \"" + to_exact_string(area(polygons)) + "\"";
  if (tight != nullptr) append_tight(out, *tight);
  if (stats != nullptr) append_stats(out, *stats);
  out += "\n}\n";
  return out;
}

std::string write_pieces_json(const std::vector<ConvexPiece>& pieces, const DecompositionMetrics* metrics) {
  std::string out = "{\n  \"pieces\": [";
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    out += i > 0 ? ",\n    " : "\n    ";
    append_ring(out, pieces[i]);
  }
  out += pieces.empty() ? "]" : "\n  ]";
  if (metrics != nullptr) append_metrics(out, *metrics);
  out += "\n}\n";
  return out;
}

}  // namespace msum
