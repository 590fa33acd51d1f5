// SPDX-License-Identifier: Apache-2.0
// Convex decompositions (paper Section 3): each maps a polygon with holes to convex pieces.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "msum/polygon.hpp"

namespace msum {

/// A convex piece: counter-clockwise, at least three vertices, no reflex vertex, positive area.
/// It may carry collinear vertices (e.g. a Steiner point where a chord of a neighbour ends).
using ConvexPiece = RatRing;

enum class DecompositionMethod {
  GreedyConvex,   ///< Section 3.2: diagonals between vertices until no reflex vertex; no holes
  Slab,           ///< Section 3.3: chords parallel to a direction from every reflex vertex
  AngleBisector,  ///< Section 3.3 (AB): one chord per reflex vertex along u->v + w->v (footnote 5)
};

/// Names as `msum decompose --method` takes them: "greedy-convex", "slab", "angle-bisector".
std::string_view to_string(DecompositionMethod method);
/// Parses a method name; Error with ErrorCode::Unsupported on an unknown name.
Result<DecompositionMethod> parse_decomposition_method(std::string_view name);
std::vector<DecompositionMethod> all_decomposition_methods();

struct DecompositionOptions {
  DecompositionMethod method = DecompositionMethod::AngleBisector;
  Point direction{0, 1};  ///< slab direction (any non-zero integer vector); vertical by default
};

struct DecompositionMetrics {
  std::size_t pieces = 0;
  std::size_t reflex_vertices = 0;  ///< of the input (interior angle > 180 degrees)
  std::size_t steiner_points = 0;   ///< piece vertices that are not input vertices
  std::size_t chords = 0;           ///< diagonals or chords added
  std::size_t max_piece_size = 0;   ///< most vertices in one piece
  double milliseconds = 0;
};

struct Decomposition {
  std::vector<ConvexPiece> pieces;
  DecompositionMetrics metrics;
};

/// Decomposes `polygon` into interior-disjoint convex pieces whose union is exactly `polygon`.
/// A convex input (no holes, no reflex vertex) is returned as one piece. Returns
/// ErrorCode::Unsupported when the method cannot take the input (greedy-convex with holes).
Result<Decomposition> decompose(const PolygonWithHoles& polygon, const DecompositionOptions& options);

/// All components of a set, pieces concatenated and metrics summed.
Result<Decomposition> decompose(const PolygonSet& set, const DecompositionOptions& options);

}  // namespace msum
