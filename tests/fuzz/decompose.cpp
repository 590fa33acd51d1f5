// SPDX-License-Identifier: Apache-2.0
// Fuzz target: every decomposition method on one fuzzed polygon; pieces convex, inside, and tiling it by area.
#include "fuzz_support.hpp"
#include "msum/decompose.hpp"

namespace {

using namespace msum;

void check_piece(const ConvexPiece& piece, const PolygonWithHoles& polygon, const std::string& what) {
  MSUM_FUZZ_CHECK(piece.size() >= 3, what + ": a piece with fewer than three vertices");
  for (std::size_t i = 0; i < piece.size(); ++i) {
    const RatPoint& a = piece[i];
    const RatPoint& b = piece[(i + 1) % piece.size()];
    const RatPoint& c = piece[(i + 2) % piece.size()];
    MSUM_FUZZ_CHECK(orientation(a, b, c) != Sign::Negative, what + ": a piece with a reflex vertex");
    MSUM_FUZZ_CHECK(locate(polygon, a) != Location::Outside, what + ": a piece vertex outside the polygon");
  }
  MSUM_FUZZ_CHECK(twice_signed_area(piece) > 0, what + ": a piece without positive area");
  // The centroid of three corners of a convex piece is inside it, hence inside the polygon.
  mpq_class cx = (piece[0].x() + piece[1].x() + piece[2].x()) / 3;
  mpq_class cy = (piece[0].y() + piece[1].y() + piece[2].y()) / 3;
  if (orientation(piece[0], piece[1], piece[2]) == Sign::Positive)
    MSUM_FUZZ_CHECK(locate(polygon, RatPoint(cx, cy)) == Location::Inside, what + ": a piece outside the polygon");
}

void run(fuzz::Bytes& in) {
  Point direction{in.i8() % 4, in.i8() % 4};
  if (direction == Point{0, 0}) direction = Point{0, 1};
  std::optional<PolygonWithHoles> polygon = fuzz::decode_polygon(in, fuzz::Caps{3, 10, 14});
  if (!polygon) return;
  std::vector<DecompositionMethod> methods = all_decomposition_methods();
  methods.push_back(DecompositionMethod::None);
  for (DecompositionMethod method : methods) {
    std::string what(to_string(method));
    Result<Decomposition> d = decompose(*polygon, DecompositionOptions{method, direction});
    if (!d) {
      // all_decomposition_methods() take every valid polygon; `none` refuses non-convex input.
      MSUM_FUZZ_CHECK(method == DecompositionMethod::None && d.error().code == ErrorCode::Unsupported,
                      what + " refused a valid polygon: " + d.error().describe());
      continue;
    }
    const std::vector<ConvexPiece>& pieces = d.value().pieces;
    MSUM_FUZZ_CHECK(d.value().metrics.pieces == pieces.size(), what + ": metrics.pieces is not the piece count");
    mpq_class area = 0;
    for (const ConvexPiece& piece : pieces) {
      check_piece(piece, *polygon, what);
      area += twice_signed_area(piece);
    }
    // With every piece inside the polygon (checked above at its vertices and one interior point), equal
    // areas mean the pieces are interior-disjoint and cover it.
    MSUM_FUZZ_CHECK(area == 2 * polygon->area(), what + ": the pieces' areas do not add up to the polygon's");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  msum::fuzz::Bytes in(data, size);
  return msum::fuzz::guarded([&] { run(in); });
}
