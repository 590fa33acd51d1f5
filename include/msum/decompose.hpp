// SPDX-License-Identifier: Apache-2.0
// Convex decompositions (paper Section 3): each maps a polygon with holes to convex pieces.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "msum/budget.hpp"
#include "msum/polygon.hpp"

namespace msum {

/// A convex piece: counter-clockwise, at least three vertices, no reflex vertex, positive area.
/// It may carry collinear vertices (e.g. a Steiner point where a chord of a neighbour ends).
using ConvexPiece = RatRing;

enum class DecompositionMethod {
  // Triangulations (Section 3.1).
  NaiveTriangulation,            ///< a triangle on each sub-polygon's closing side, recursively
  MinMaxDegreeTriangulation,     ///< minimum over triangulations of the maximum vertex degree (DP)
  MinDegreeSquaresTriangulation, ///< minimum over triangulations of the sum of squared degrees (DP)
  // Convex decompositions without Steiner points (Section 3.2, Appendix A.1).
  GreedyConvex,                  ///< diagonals between vertices until no reflex vertex
  HertelMehlhorn,                ///< triangulate, then drop every inessential diagonal (<= 4 x optimum)
  MinConvex,                     ///< fewest convex pieces without Steiner points (Keil)
  MinDegreeSquaresConvex,        ///< without Steiner points, minimum sum of squared degrees (modified Keil)
  MinLengthConvex,               ///< without Steiner points, minimum total diagonal length (Theorem A.1)
  // Convex decompositions with Steiner points (Sections 3.3 and 5.3).
  Slab,                          ///< chords parallel to a direction from every reflex vertex
  AngleBisector,                 ///< AB: one chord per reflex vertex along u->v + w->v (footnote 5)
  Kd,                            ///< alternating vertical/horizontal cuts at the median reflex vertex
  MinLengthAngleBisector,        ///< per reflex vertex, the shortest one or two eliminating chords
  AngleBisectorKd,               ///< AB where both neighbours are convex, KD for the rest
  ImprovedAngleBisector,         ///< per reflex vertex, a 2-reflex eliminator if any, else AB
  ReflexAngleBisector,           ///< all 2-reflex eliminators first, then AB
  SmallSideAngleBisector,        ///< 2-reflex eliminators with the fewest reflex vertices on one side, then AB
  // Both inputs together (Section 5.2, Appendix A.2-A.3).
  Mixed,                         ///< minimum of c(D_PQ) = k_Q(2 Delta_P + pi_P) + k_P(2 Delta_Q + pi_Q)
  None,                          ///< the input as one piece; Unsupported unless it is convex
};

/// Names as `msum decompose --method` takes them, e.g. "min-convex", "angle-bisector".
std::string_view to_string(DecompositionMethod method);
/// Parses a method name; Error with ErrorCode::Unsupported on an unknown name.
Result<DecompositionMethod> parse_decomposition_method(std::string_view name);
/// Every method that decomposes any valid polygon: all but `none` (which takes convex input only).
std::vector<DecompositionMethod> all_decomposition_methods();
/// True for the methods whose pieces have only input vertices as corners (the triangulations,
/// the Section 3.2 methods, min-length-convex, mixed and none); they take holes by first
/// bridging them to the outer boundary (footnote 4), which forfeits their optimality.
bool is_vertex_only(DecompositionMethod method);

struct DecompositionOptions {
  DecompositionMethod method = DecompositionMethod::AngleBisector;
  Point direction{0, 1};  ///< slab direction (any non-zero integer vector); vertical by default
  /// false: the pieces only, for callers that sum them: no check of the pieces against the input,
  /// and of the metrics only `pieces` and `chords` (the Steiner count and the graph metrics cost
  /// more than a small polygon's decomposition).
  bool metrics = true;
  /// Limits for this call (budget.hpp; null: the thread's active one, if any); a limit reached
  /// throws LimitExceeded.
  Budget* budget = nullptr;
};

/// Metrics of a decomposition. The decomposition graph has the input vertices and the Steiner
/// points as vertices, and the boundary edges and chords (split wherever a vertex lies on them)
/// as edges; a vertex's degree counts boundary edges and chords alike.
struct DecompositionMetrics {
  std::size_t pieces = 0;
  std::size_t reflex_vertices = 0;  ///< of the input (interior angle > 180 degrees)
  std::size_t steiner_points = 0;   ///< piece vertices that are not input vertices
  std::size_t chords = 0;           ///< diagonals or chords added (bridges to holes included)
  std::size_t max_piece_size = 0;   ///< most vertices in one piece
  std::size_t degree_squares = 0;   ///< sum over graph vertices of degree^2
  std::size_t max_degree = 0;       ///< largest degree in the decomposition graph
  double chord_length = 0;          ///< total length of the chords (display only: rounded square roots)
  double milliseconds = 0;
};

struct Decomposition {
  std::vector<ConvexPiece> pieces;
  DecompositionMetrics metrics;
};

/// Decomposes `polygon` into interior-disjoint convex pieces whose union is exactly `polygon`.
/// A convex input (no holes, no reflex vertex) is returned as one piece. Returns
/// ErrorCode::Unsupported when the method cannot take the input (`none` on a non-convex input).
/// `mixed` alone decomposes the polygon for a sum with itself (decompose_mixed takes a partner).
Result<Decomposition> decompose(const PolygonWithHoles& polygon, const DecompositionOptions& options);

/// All components of a set, pieces concatenated and metrics summed.
Result<Decomposition> decompose(const PolygonSet& set, const DecompositionOptions& options);

/// The decomposition of polygons that no integer grid holds (the exact rational path, DESIGN.md;
/// docs/design/rational.md): `slab` only, chords parallel to options.direction, every
/// coordinate an exact rational. The polygons must be valid (from_rat_rings: outer rings
/// counter-clockwise, holes clockwise). Metrics: pieces, reflex vertices, Steiner points,
/// chords, largest piece and chord length as decompose() reports them; degree_squares and
/// max_degree are not computed on this path (0). Any other method: ErrorCode::OutOfRange,
/// saying that those methods need a grid and that slab does not.
Result<Decomposition> decompose_rational(const RatPolygonSet& set, const DecompositionOptions& options);

/// Section 5.2 / Appendix A: decompositions of P and Q, without Steiner points, minimising
/// c(D_PQ) = k_Q (2 Delta_P + pi_P) + k_P (2 Delta_Q + pi_Q) (k pieces, Delta total diagonal
/// length, pi perimeter). With `fixed_q`, Q keeps that decomposition and only P is chosen.
/// 2 Delta + pi is the summed perimeter of the pieces (a bridge to a hole counts as a diagonal).
/// The minimum is exact (costs compared as sums of square roots). Holes are bridged first
/// (footnote 4), so with holes the result is optimal for the bridged rings only. Each
/// Decomposition carries the metrics decompose() reports; its milliseconds is the wall time of
/// the whole call.
struct MixedDecomposition {
  Decomposition p;
  Decomposition q;
  double cost = 0;  ///< c(D_PQ), for display
};
Result<MixedDecomposition> decompose_mixed(const PolygonSet& p, const PolygonSet& q);
/// P chosen to minimise c(D_PQ) against the given decomposition of Q (whose pieces may have
/// Steiner points). ErrorCode::Unsupported when `fixed_q` has no pieces or their total area is
/// not Q's.
Result<Decomposition> decompose_mixed_against(const PolygonSet& p, const PolygonSet& q, const Decomposition& fixed_q);

}  // namespace msum
