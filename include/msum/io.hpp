// SPDX-License-Identifier: Apache-2.0
// Formats in and out: .dat (CGAL), WKT, GeoJSON, exact JSON, SVG; exact mapping onto the grid.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "msum/polygon.hpp"
#include "msum/sum.hpp"

namespace msum {

// ---- Reading --------------------------------------------------------------------------------

/// Polygons as read, before validation: exact rational rings, polygon -> rings (0 = outer).
struct ParsedInput {
  std::string file;  ///< the file as given, with its ":K" selector if any (names it in errors)
  std::vector<std::vector<RatRing>> polygons;
};

struct ParseOptions {
  int feature = 0;  ///< GeoJSON: which feature of a FeatureCollection (0-based)
};

/// Reads a polygon file; the format comes from the extension (.dat, .wkt, .geojson, .json).
/// "FILE:1" / "FILE:2" select the first / second polygon of a two-polygon .dat file (CGAL's
/// bench files). Coordinates are read exactly (integers, p/q, decimals; never via double).
/// Errors: ErrorCode::Syntax (with file and, where known, line/ring/vertex in the message).
Result<ParsedInput> parse_polygon_file(const std::string& spec, const ParseOptions& options = {});
/// The same from text already in memory (`format_hint` is an extension such as ".wkt").
Result<ParsedInput> parse_polygon_text(std::string_view text, std::string_view format_hint,
                                       const std::string& file_name = "<input>");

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

// ---- Writing --------------------------------------------------------------------------------
// Writers take canonical polygons already in output units.

enum class Format { Dat, Wkt, GeoJson, Json, Svg };
Result<Format> parse_format(std::string_view name);  ///< "dat", "wkt", "geojson", "json", "svg"
std::string_view to_string(Format format);

/// Count of polygons, then each as outer ring (n, then n "x y" lines, exact p/q), hole count,
/// and each hole the same way.
std::string write_dat(const std::vector<RatPolygonWithHoles>& polygons);
std::string write_wkt(const std::vector<RatPolygonWithHoles>& polygons);       ///< MULTIPOLYGON, doubles
std::string write_geojson(const std::vector<RatPolygonWithHoles>& polygons);   ///< doubles, for viewing
/// Exact JSON: {"polygons":[{"outer":[["x","y"],...],"holes":[...]}], "area":"p/q",
/// "tight":{"points":[["x","y"],...],"segments":[[["x","y"],["x","y"]],...]}, "stats":{...}} with
/// coordinates as exact strings such as "7/2"; "tight" only when given.
std::string write_json(const std::vector<RatPolygonWithHoles>& polygons, const SumStats* stats = nullptr,
                       const TightSet* tight = nullptr);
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
  std::vector<RatPolygonWithHoles> p, q;
  std::vector<ConvexPiece> pieces_p, pieces_q;
  std::vector<RatPolygonWithHoles> sum;
  std::vector<std::pair<RatPoint, RatPoint>> arrangement_edges;
};
std::string write_svg(const SvgScene& scene);

}  // namespace msum
