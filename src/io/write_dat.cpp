// SPDX-License-Identifier: Apache-2.0
// .dat writers (CGAL's text format, exact p/q): polygon sets and decomposition pieces.
#include "msum/io.hpp"

namespace msum {

namespace {

void append_ring(std::string& out, const RatRing& ring) {
  out += std::to_string(ring.size());
  out += '\n';
  for (const RatPoint& v : ring) {
    out += to_exact_string(v.x());
    out += ' ';
    out += to_exact_string(v.y());
    out += '\n';
  }
}

}  // namespace

std::string write_dat(const std::vector<RatPolygonWithHoles>& polygons) {
  std::string out = std::to_string(polygons.size()) + "\n";
  for (const RatPolygonWithHoles& p : polygons) {
    append_ring(out, p.outer);
    out += std::to_string(p.holes.size());
    out += '\n';
    for (const RatRing& h : p.holes) append_ring(out, h);
  }
  return out;
}

std::string write_pieces_dat(const std::vector<ConvexPiece>& pieces) {
  std::string out = std::to_string(pieces.size()) + "\n";
  for (const ConvexPiece& piece : pieces) append_ring(out, piece);
  return out;
}

}  // namespace msum
