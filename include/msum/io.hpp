// SPDX-License-Identifier: Apache-2.0
// Formats in and out: .dat (CGAL), WKT, GeoJSON, exact JSON, SVG; exact mapping onto the grid.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "msum/apps.hpp"
#include "msum/boolean.hpp"
#include "msum/nesting.hpp"
#include "msum/polygon.hpp"
#include "msum/sum.hpp"

namespace msum {

// ---- Reading --------------------------------------------------------------------------------

/// Polygons as read, before validation: exact rational rings, polygon -> rings (0 = outer).
struct ParsedInput {
  std::string file;  ///< the file as given, with its ":K" selector if any (names it in errors)
  std::vector<std::vector<RatRing>> polygons;
  std::string format;  ///< the reader that read it: ".dat", ".wkt" or ".geojson"
  /// What the reader repaired and the user should hear about, one sentence each, located like an
  /// error ("a.wkt: polygon 0, ring 1: ..."); the CLI prints them on stderr as notes.
  std::vector<std::string> notes;
  /// Instead of polygons, an operand without interior: one point (WKT POINT, GeoJSON Point) or
  /// the two ends of a segment (a LINESTRING / LineString of two positions). Only a sum with a
  /// polygon set takes one (minkowski_sum with a PointOrSegment); map_inputs refuses it.
  std::vector<RatPoint> points;
};

struct ParseOptions {
  int feature = 0;  ///< GeoJSON: which feature of a FeatureCollection (0-based)
};

/// Reads a polygon file; the format comes from the extension (.dat, .wkt, .geojson, .json).
/// "FILE:1" / "FILE:2" select the first / second polygon of a two-polygon .dat file (CGAL's
/// bench files). Coordinates are read exactly (integers, p/q, decimals; never via double).
/// Errors: ErrorCode::Io when the file cannot be opened or read; ErrorCode::Syntax (with file and,
/// where known, line/ring/vertex in the message). A WKT ring that does not repeat its first vertex
/// is closed, with a note; GeoJSON rings must be closed (RFC 7946).
Result<ParsedInput> parse_polygon_file(const std::string& spec, const ParseOptions& options = {});
/// The same from text already in memory (`format_hint` is an extension such as ".wkt").
Result<ParsedInput> parse_polygon_text(std::string_view text, std::string_view format_hint,
                                       const std::string& file_name = "<input>", const ParseOptions& options = {});

/// A motion-planning scene in the discopygal JSON format: {"obstacles": [{"__class__":
/// "ObstaclePolygon", "poly": [[x, y], ...]}, ...], "robots": [{"__class__": "RobotPolygon", "poly":
/// [[x, y], ...], "start": [x, y], "end": [x, y]}]}, numbers read exactly from their text, the
/// robot's vertices relative to its reference point, "end" the goal. Every polygon validated
/// (errors name the file, the obstacle as polygon K, and the vertex). ErrorCode::Unsupported for
/// several robots, a disc obstacle, or a robot that is not a polygon; Syntax for a scene without
/// a robot; Io as parse_polygon_file.
Result<Scene> parse_scene_file(const std::string& path);
Result<Scene> parse_scene_text(std::string_view text, const std::string& file_name = "<scene>");

/// A plain msum scene: the robot (one polygon, relative to its reference point) and the obstacles
/// from polygon files of any input format, start and goal given. Errors as parse_polygon_file and
/// from_rat_rings, naming the file and polygon; ErrorCode::Unsupported for a robot file that
/// holds several polygons.
Result<Scene> scene_from_files(const std::string& robot, const std::vector<std::string>& obstacles,
                               const RatPoint& start, const RatPoint& goal);
/// The same from inputs already parsed (msum serve and msum batch read texts).
Result<Scene> scene_from_inputs(const ParsedInput& robot, const std::vector<ParsedInput>& obstacles, const RatPoint& start,
                                const RatPoint& goal);
/// Every polygon of a parsed input, validated as exact rationals (from_rat_rings); errors name the
/// file and polygon. A point or segment operand is ErrorCode::Unsupported.
Result<RatPolygonSet> exact_polygons(const ParsedInput& input);
/// "X,Y" as an exact point (each number as parse_polygon_file reads one); errors name `what`.
Result<RatPoint> parse_exact_point(std::string_view text, const std::string& what);

/// An ESICUP strip-packing instance: {"name", "items": [{"id", "demand", "allowed_orientations":
/// [degrees], "shape": {"type": "simple_polygon", "data": [[x, y], ...]}}], "strip_height"} (or the
/// PascalCase keys of older files), numbers exact. Items validated (errors name the item as
/// polygon K and the vertex); a non-numeric orientation is "unknown orientation value"
/// (ErrorCode::Syntax); a shape that is not a simple_polygon is ErrorCode::Unsupported.
Result<NestingInstance> parse_nesting_file(const std::string& path);
Result<NestingInstance> parse_nesting_text(std::string_view text, const std::string& file_name = "<instance>");

/// Most digits a number token may have (numerator and denominator of p/q together, or the
/// mantissa of a decimal); with exponents limited to |e| <= 1000, every admissible number has
/// numerator and denominator below 10^11000, so the exact rational path stays computable. A
/// longer token is ErrorCode::OutOfRange: the one number msum cannot represent (exit status 4).
inline constexpr std::size_t kMaxNumberDigits = 10000;

/// Largest power of ten --scale accepts (10^18 x |c| must still fit kMaxAbsCoord to be usable),
/// and the largest one chosen automatically.
inline constexpr int kMaxScaleExponent = 18;
inline constexpr int kMaxAutoScaleExponent = 9;

struct GridOptions {
  std::optional<int> scale_exponent;  ///< --scale: multiply by 10^k; chosen automatically if unset
  bool snap = false;                  ///< --snap: round to the grid instead of failing
};

/// How rational input was mapped onto the integer grid: coordinates were multiplied by
/// 10^scale_exponent (and rounded to the nearest integer when snapped).
struct GridMapping {
  int scale_exponent = 0;
  bool snapped = false;
  std::size_t moved_vertices = 0;  ///< vertices that snapping moved
  mpq_class max_moved;             ///< largest |dx| or |dy| moved, in input units
};

/// Chooses one scale for all inputs (so that their sum lives on one grid): the smallest k >= 0
/// that makes every coordinate an integer within kMaxAbsCoord. Errors: ErrorCode::Inexact when
/// no such k exists and !snap; ErrorCode::OutOfRange when a coordinate is too large even at k.
Result<GridMapping> choose_grid(const std::vector<const ParsedInput*>& inputs, const GridOptions& options);

/// Maps onto the grid and validates. Errors name file, polygon, ring, vertex and the defect.
Result<PolygonSet> to_polygon_set(const ParsedInput& input, const GridMapping& mapping);

/// Divides every coordinate by 10^scale_exponent: back to input units.
std::vector<RatPolygonWithHoles> unscale(std::vector<RatPolygonWithHoles> polygons, int scale_exponent);
RatRing unscale(RatRing ring, int scale_exponent);
TightSet unscale(TightSet tight, int scale_exponent);

// ---- The workflow of every front end: inputs onto one exact grid, compute, back to input units ----

/// How a command's inputs were mapped: onto one integer grid (scale 10^k, optional snapping, and
/// an exact integer translation per input when only that keeps them in range), or, when no
/// grid holds them exactly, validated as exact rationals for the rational path. The grid
/// coordinates of input i are 10^k x (input) - offsets[i].
struct InputMapping {
  SumPath path = SumPath::Grid;
  GridMapping grid;                  ///< Grid: the common scale and snapping
  std::vector<RatPoint> offsets;     ///< Grid: per input, integers subtracted on the grid ((0, 0) unless needed)
  std::vector<PolygonSet> sets;      ///< Grid: each input on the grid, validated
  std::vector<RatPolygonSet> exact;  ///< Rational: each input in input units, validated (from_rat_rings)
  std::string reason;                ///< Rational: why no grid holds the inputs (the grid's refusal)
  bool translated() const;           ///< some offset is not (0, 0)
};

struct InputMappingOptions {
  GridOptions grid;
  /// One offset for all inputs (msum boolean: op(A + t, B + t) = op(A, B) + t holds only for a
  /// common t); otherwise each input is centred on its own box ((P + a) + (Q + b) = P + Q + a + b).
  bool common_offset = false;
  /// Refuse the rational path (ErrorCode OutOfRange / Inexact as choose_grid): for commands
  /// that have only a grid implementation (msum decompose).
  bool require_grid = false;
};

/// Maps parsed inputs (choose_grid first; if it refuses for range or exactness, the same scale
/// rules with translation; if that does not fit either, the exact rational path) and validates
/// them. Errors name file, polygon, ring, vertex and the defect; on the translated grid and the
/// rational path, points are told in input units. Only ErrorCode::Unsupported (a --scale out of
/// bounds) and invalid input are refused, unless require_grid.
Result<InputMapping> map_inputs(const std::vector<const ParsedInput*>& inputs, const InputMappingOptions& options);

/// An exact affine map back to input units: v -> (v + offset) / 10^scale_exponent.
struct UnitMap {
  int scale_exponent = 0;
  RatPoint offset;
  RatPoint operator()(const RatPoint& v) const;
  RatRing operator()(RatRing ring) const;
  std::vector<RatRing> operator()(std::vector<RatRing> rings) const;
  RatPolygonSet operator()(RatPolygonSet set) const;
  PointsAndSegments operator()(PointsAndSegments set) const;
  std::vector<std::pair<RatPoint, RatPoint>> operator()(std::vector<std::pair<RatPoint, RatPoint>> edges) const;
};
/// The map of input i's grid coordinates, and that of a sum of inputs 0 and 1 (offsets added).
UnitMap input_units(const InputMapping& mapping, std::size_t input);
UnitMap sum_units(const InputMapping& mapping);

/// Input i as exact polygons in input units (for pictures and summaries).
RatPolygonSet input_polygons(const InputMapping& mapping, std::size_t input);
std::size_t input_vertex_count(const InputMapping& mapping, std::size_t input);
std::size_t input_hole_count(const InputMapping& mapping, std::size_t input);

/// Inputs 0 + 1 on their path, every part of the result (polygons, tight set, pieces,
/// arrangement edges) in input units. On the grid path, options.force_rational sends the
/// inputs (in input units) to the rational path instead; results are the same bytes.
Result<SumResult> sum_inputs(const InputMapping& mapping, const SumOptions& options);

/// op(input 0, input 1) in input units (boolean_operation needs no grid; on the grid path the
/// inputs must share one offset: InputMappingOptions::common_offset).
BooleanResult boolean_inputs(const InputMapping& mapping, BooleanOp op);
/// Its two steps, for timing the operation alone (msum bench --op): the operands as exact sets
/// (on the common grid, or in input units on the rational path), and a result back in input units.
struct BooleanOperands {
  RatPolygonSet a, b;
};
BooleanOperands boolean_operands(const InputMapping& mapping);
BooleanResult boolean_in_input_units(BooleanResult result, const InputMapping& mapping);

// ---- Writing --------------------------------------------------------------------------------
// Writers take canonical polygons already in output units.

enum class Format { Dat, Wkt, GeoJson, Json, Svg };
Result<Format> parse_format(std::string_view name);  ///< "dat", "wkt", "geojson", "json", "svg"
std::string_view to_string(Format format);

/// Count of polygons, then each as outer ring (n, then n "x y" lines, exact p/q), hole count,
/// and each hole the same way.
std::string write_dat(const std::vector<RatPolygonWithHoles>& polygons);
/// MULTIPOLYGON, doubles. With `tight` (even an empty one): GEOMETRYCOLLECTION (MULTIPOLYGON (...),
/// POINT (x y)..., LINESTRING (x1 y1, x2 y2)...), points first, each in the tight set's order.
std::string write_wkt(const std::vector<RatPolygonWithHoles>& polygons, const TightSet* tight = nullptr);
/// A FeatureCollection whose first feature is the MultiPolygon, doubles, for viewing. With `tight`,
/// then one Point feature per tight point and one LineString per tight segment, each with
/// properties {"msum:tight": true}.
std::string write_geojson(const std::vector<RatPolygonWithHoles>& polygons, const TightSet* tight = nullptr);
/// Exact JSON: {"polygons":[{"outer":[["x","y"],...],"holes":[...]}], "area":"p/q",
/// "tight":{"points":[["x","y"],...],"segments":[[["x","y"],["x","y"]],...]}, "stats":{...}} with
/// coordinates as exact strings such as "7/2"; "tight" only when given.
std::string write_json(const std::vector<RatPolygonWithHoles>& polygons, const SumStats* stats = nullptr,
                       const TightSet* tight = nullptr);
/// Exact JSON of a plan: {"reachable": bool, "shortest": bool, "start": ["x","y"], "goal": [...],
/// "path": [["x","y"], ...] and "length": double (reachable only), "stats": {...}}.
std::string write_plan_json(const PlanResult& result, const Scene& scene, bool shortest);
/// {"overlapping": bool, "direction": ["dx","dy"] (when given), "vector": ["x","y"], "length2":
/// "p/q", "length": double}.
std::string write_separation_json(const Separation& separation, const RatPoint* direction = nullptr);
/// JSON lines of msum nfp: a header {"type": "instance", "name", "items", "oriented_items": [{"item",
/// "orientation", "cos", "sin", "exact", "error_degrees", "reference"}], "tolerance_degrees",
/// "strip_length", "strip_height", "nfps", "sums", "from_cache"}, then per ordered pair {"type":
/// "nfp", "a": {"item", "orientation"}, "b": {...}, "polygons", "area", "tight"} and per oriented
/// item {"type": "ifp", "b": {...}, "polygons", "area", "tight"}; each line ends in '\n'.
std::string write_nfp_header(const NfpSet& set, const NestingInstance& instance, double tolerance_degrees);
std::string write_nfp_line(const NfpSet& set, const NestingInstance& instance, const NoFitPolygon& nfp);
std::string write_ifp_line(const NfpSet& set, const NestingInstance& instance, const InnerFit& ifp);
/// Every line of msum nfp: the header, the nfp lines in pair order, the ifp lines.
std::string write_nfp_lines(const NfpSet& set, const NestingInstance& instance, double tolerance_degrees);
/// {"fits": true, "placement": ["x","y"]} or {"fits": false}.
std::string write_placement_json(const std::optional<RatPoint>& placement);
/// Piece count, then each convex piece as a ring, exactly (msum decompose --format dat).
std::string write_pieces_dat(const std::vector<ConvexPiece>& pieces);
/// Exact JSON of decomposition pieces: {"pieces":[[["x","y"],...],...], "metrics":{...}}.
std::string write_pieces_json(const std::vector<ConvexPiece>& pieces, const DecompositionMetrics* metrics = nullptr);

/// A rational as exact text: "7", "-7/2" (lowest terms; integers without a denominator).
std::string to_exact_string(const mpq_class& value);
/// The double nearest to a rational, as the shortest decimal that reads back as it (viewing formats).
std::string to_double_string(const mpq_class& value);
/// A double the same way (std::to_chars shortest round trip), e.g. "0.1", "1e+20".
std::string to_double_string(double value);

/// What an SVG picture shows; empty parts are left out.
struct SvgScene {
  /// What the legend calls the inputs and the sum (a configuration space: "obstacles", "robot",
  /// "C-obstacles").
  std::string p_name = "P", q_name = "Q", sum_name = "P + Q";
  std::vector<RatPolygonWithHoles> p, q;
  std::vector<ConvexPiece> pieces_p, pieces_q;
  std::vector<RatPolygonWithHoles> sum;
  std::vector<std::pair<RatPoint, RatPoint>> arrangement_edges;
  TightSet tight;  ///< drawn over the sum: points as dots, segments as thick lines
  /// A plan: the robot placed at the start and at the goal (drawn like q), the path of its
  /// reference point, and for an unreachable goal the free-space component of the start.
  std::vector<RatPolygonWithHoles> placements;
  std::vector<RatPoint> path;
  std::vector<RatPoint> markers;  ///< start and goal, drawn as circles
  std::vector<RatPolygonWithHoles> free_region;
  PointsAndSegments free_degenerate;
  bool free_region_unbounded = false;  ///< the component also holds the unbounded face (legend note)
};
std::string write_svg(const SvgScene& scene);

}  // namespace msum
