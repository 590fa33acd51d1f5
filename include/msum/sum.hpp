// SPDX-License-Identifier: Apache-2.0
// Minkowski sums: convex + convex, and the decomposition pipeline of the paper (Section 2).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "msum/budget.hpp"
#include "msum/decompose.hpp"
#include "msum/polygon.hpp"

namespace msum {

/// Exact Minkowski sum of two convex pieces by merging their edge sequences by angle, O(m + n).
/// The result is counter-clockwise, strictly convex (collinear vertices removed) and starts at
/// its lexicographically smallest vertex. `b` may also be a segment, given as its two distinct
/// ends: the sum is `a` swept along it.
ConvexPiece convex_sum(const ConvexPiece& a, const ConvexPiece& b);

enum class SumMethod { Auto, Decomposition, ReducedConvolution, FullConvolution };
/// "auto", "decomposition", "reduced-convolution", "full-convolution" (the CLI's --method).
std::string_view to_string(SumMethod method);
std::optional<SumMethod> parse_sum_method(std::string_view name);

/// The tight set T = int(P + Q) \ C, C = int(P) + Q (docs/DESIGN.md): placements of Q where it
/// touches P without overlapping, inside the sum (a perfect fit in a pocket, a passage exactly as
/// wide as Q). Segments are closed (an end may lie on the boundary of the sum) and maximal, with
/// ends in lexicographic order; points are the isolated ones. Both lists sorted.
using TightSet = PointsAndSegments;
enum class UnionMethod { Arrangement, Incremental, DivideConquer };
/// "arrangement", "incremental", "divide-conquer" (the CLI's --union).
std::string_view to_string(UnionMethod method);
std::optional<UnionMethod> parse_union_method(std::string_view name);

/// Where a sum was computed: on the integer grid (the fixed-width fast path, every input vertex
/// within kMaxAbsCoord after an exact scale and translation) or on the exact rational path
/// (any rationals; slower, never refused). docs/design/rational.md.
enum class SumPath { Grid, Rational };
const char* to_string(SumPath path);  ///< "grid", "rational"

struct SumOptions {
  SumMethod method = SumMethod::Auto;
  DecompositionOptions decomposition_p;
  DecompositionOptions decomposition_q;
  UnionMethod union_method = UnionMethod::DivideConquer;  ///< fastest here; Arrangement is the paper's own
  bool keep_details = false;  ///< also return the pieces and the arrangement (for pictures)
  bool tight_set = false;     ///< also compute the tight set (builds the full arrangement: slower)
  /// Rational operands only: take the exact rational path even where a grid fits (tests compare
  /// the two paths; benchmarks time them).
  bool force_rational = false;
  /// Limits for this call (budget.hpp): made the thread's active budget for the call's duration
  /// (null: the active one, if any, still applies). A limit reached throws LimitExceeded.
  Budget* budget = nullptr;
};

struct SumStats {
  SumPath path = SumPath::Grid;           ///< Rational: the slow path, with its own decomposition
  SumMethod method_run = SumMethod::Decomposition;  ///< the method that ran (auto's choice)
  /// The decompositions that ran (the Decomposition method only; auto chooses them too).
  DecompositionMethod decomposition_p_run = DecompositionMethod::None, decomposition_q_run = DecompositionMethod::None;
  std::size_t holes_filled = 0;           ///< input holes dropped as covered anyway (hole_filter.cpp)
  std::size_t collision_tests = 0;        ///< reduced convolution: faces decided by the collision test
  /// auto: its model's predicted costs of the reduced convolution and of the decomposition, in
  /// microseconds of this machine (0 when not predicted: another method, or too few segments).
  double auto_cost_convolution = 0, auto_cost_decomposition = 0;
  std::size_t pieces_p = 0;
  std::size_t pieces_q = 0;
  std::size_t convex_sums = 0;            ///< pairs P_i + Q_j summed
  std::size_t input_segments = 0;         ///< edges of all convex sums; the convolution's segments
  std::size_t arrangement_vertices = 0;
  std::size_t arrangement_edges = 0;
  std::size_t arrangement_faces = 0;      ///< bounded face cycles
  std::size_t union_merges = 0;           ///< arrangements built by divide-and-conquer / incremental union
  std::size_t output_vertices = 0;
  std::size_t holes = 0;
  double ms_decompose = 0;
  double ms_convex_sums = 0;              ///< the convex sums; generating the convolution
  double ms_union = 0;
  double ms_tight = 0;                    ///< the tight set, when asked for
  std::uint64_t predicates_filtered = 0;
  std::uint64_t predicates_exact = 0;
  std::uint64_t constructions = 0;
};

/// Every SumStats field with its name, in output order: the one list that `--format json`, `msum
/// bench` and any other writer of statistics use, so a field added here appears in all of them.
/// `f(name, value)` is called with std::size_t, std::uint64_t, double or std::string_view values.
template <class F>
void visit_stats(const SumStats& s, F&& f) {
  f("path", to_string(s.path));
  f("method_run", to_string(s.method_run));
  const bool decomposed = s.method_run == SumMethod::Decomposition;
  f("decomposition_p_run", decomposed ? to_string(s.decomposition_p_run) : std::string_view());
  f("decomposition_q_run", decomposed ? to_string(s.decomposition_q_run) : std::string_view());
  f("pieces_p", s.pieces_p);
  f("pieces_q", s.pieces_q);
  f("convex_sums", s.convex_sums);
  f("input_segments", s.input_segments);
  f("arrangement_vertices", s.arrangement_vertices);
  f("arrangement_edges", s.arrangement_edges);
  f("arrangement_faces", s.arrangement_faces);
  f("union_merges", s.union_merges);
  f("holes_filled", s.holes_filled);
  f("collision_tests", s.collision_tests);
  f("auto_cost_convolution", s.auto_cost_convolution);
  f("auto_cost_decomposition", s.auto_cost_decomposition);
  f("output_vertices", s.output_vertices);
  f("holes", s.holes);
  f("ms_decompose", s.ms_decompose);
  f("ms_convex_sums", s.ms_convex_sums);
  f("ms_union", s.ms_union);
  f("ms_tight", s.ms_tight);
  f("predicates_filtered", s.predicates_filtered);
  f("predicates_exact", s.predicates_exact);
  f("constructions", s.constructions);
}

struct SumResult {
  std::vector<RatPolygonWithHoles> polygons;  ///< canonical (polygon.hpp, canonicalize)
  SumStats stats;
  bool has_tight_set = false;  ///< SumOptions::tight_set was asked for
  TightSet tight;
  // Filled only with SumOptions::keep_details:
  std::vector<ConvexPiece> pieces_p, pieces_q;
  std::vector<std::pair<RatPoint, RatPoint>> arrangement_edges;
};

/// P + Q for closed polygonal sets. The convolution methods build one arrangement of the
/// convolution segments (docs/design/convolution.md) and ignore the decomposition and union
/// options; Auto runs the reduced convolution, or the small-side angle-bisector decomposition
/// with the given union where a cost model predicts it cheaper (stats.method_run says which). Errors: Unsupported for a decomposition that
/// cannot take an input; an error about one operand has Error::file "P" or "Q".
Result<SumResult> minkowski_sum(const PolygonSet& p, const PolygonSet& q, const SumOptions& options = {});

/// P + Q for exact rational operands (valid polygons with holes, e.g. from from_rat_rings:
/// outer rings counter-clockwise, holes clockwise; members may overlap). When an integer scale
/// (the least common multiple of all denominators) and a translation of each operand to the
/// centre of its box bring every vertex within kMaxAbsCoord, the sum runs on the grid fast path
/// with all options, and results (polygons, tight set, pieces, arrangement edges) are mapped back
/// exactly: (P + a) + (Q + b) = (P + Q) + (a + b), and canonical form is invariant under
/// translation and positive scaling, so the bytes are those of the grid sum. Otherwise (or with
/// force_rational) it runs on the exact rational path: each polygon is cut into convex pieces
/// by horizontal slab chords (src/decompose/rational_slab.hpp; the method and decomposition options
/// are ignored there, stats.path says Rational), every pair is summed and the union taken as options say,
/// without the grid path's hole filter. Same errors as the grid overload.
Result<SumResult> minkowski_sum(const RatPolygonSet& p, const RatPolygonSet& q, const SumOptions& options = {});

/// The union of convex pieces (each counter-clockwise), by the arrangement algorithm: build the
/// arrangement of all their edges, give every face its coverage count, and return the boundary
/// of the covered region as canonical polygons with holes. Fills the arrangement fields of stats.
/// An operand without interior: the point a (when b == a) or the segment [a, b] (a point robot,
/// a rod translating among polygonal obstacles).
struct PointOrSegment {
  RatPoint a, b;
  bool is_point() const { return a == b; }
};

/// P + q for a polygon set P and a point or a segment q, exactly. A point translates P. For a
/// segment, P's members are first united (Boolean union: members may overlap or share edges).
/// Where the union and b - a fit an integer grid of their own (the least common denominator,
/// centred), the union is cut there into Hertel-Mehlhorn pieces and the result mapped back
/// exactly (stats.path Grid); otherwise, or with options.force_rational, into horizontal slab
/// pieces in input units (src/decompose/rational_slab.hpp; stats.path Rational). Each piece is
/// summed with the segment (convex_sum: a piece and a two-vertex "polygon", O(piece size)), and
/// the sums are united by options.union_method; the decomposition and method options are
/// otherwise ignored (stats.method_run is Decomposition, decomposition_p_run the pieces used). The tight set
/// (options.tight_set) is T = int(P + q) \ (int(P) + q): placements z where the segment z - q lies
/// in P's closure without meeting its interior yet every placement nearby meets it (a rod in a
/// crack exactly its own width: zero); it is decided per candidate by an exact test of z - q
/// against int(P), since the pieces' interiors miss the chords between pieces. A point has T = {}.
/// P must be valid (from_rat_rings).
Result<SumResult> minkowski_sum(const RatPolygonSet& p, const PointOrSegment& q, const SumOptions& options = {});

std::vector<RatPolygonWithHoles> union_of_convex(const std::vector<ConvexPiece>& pieces, SumStats* stats = nullptr,
                                                 std::vector<std::pair<RatPoint, RatPoint>>* edges = nullptr);

/// The tight set of the union of convex pieces: edges and vertices of their arrangement (with
/// cancelled edges kept) that have covered faces on all sides and lie inside no piece's interior.
/// Since int(P) + Q is the union of the open convex sums, this is P + Q's tight set when `pieces`
/// are all the sums P_i + Q_j of convex decompositions of P and Q (holes not filled).
TightSet tight_set_of_convex(const std::vector<ConvexPiece>& pieces);

/// The same set by divide and conquer: unite each half of the pieces recursively, then merge the
/// two boundaries in one arrangement (paper Section 2, Remark 1). Stats report the largest
/// arrangement built (arrangement_*) and the number built (union_merges).
std::vector<RatPolygonWithHoles> union_divide_conquer(const std::vector<ConvexPiece>& pieces, SumStats* stats = nullptr);

/// The same set incrementally: pieces added one by one in a random order drawn from `seed`, each
/// merged into the running union's boundary (the paper's incremental union algorithm).
std::vector<RatPolygonWithHoles> union_incremental(const std::vector<ConvexPiece>& pieces, SumStats* stats = nullptr,
                                                   std::uint64_t seed = 1);

}  // namespace msum
