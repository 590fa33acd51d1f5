// SPDX-License-Identifier: Apache-2.0
// Loads command inputs: parse each file, one choose_grid call for all, validate into PolygonSets.
#include "inputs.hpp"

#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>

#include "msum/budget.hpp"

#include "feature_select.hpp"
#include "stopwatch.hpp"

namespace msum::cli {

void add_input_options(CLI::App& command, InputOptions& o) {
  o.scale_option = command.add_option("--scale", o.scale,
                                      "Multiply input coordinates by 10^K to put them on the integer grid "
                                      "(default: the smallest K that makes every coordinate exact; where no grid "
                                      "holds the input, msum computes on the exact rational path)")
                       ->type_name("K")
                       ->check(CLI::Range(0, kMaxScaleExponent));
  command.add_flag("--snap", o.snap,
                   "Round coordinates that are not exact at the chosen scale to the nearest grid point "
                   "(and report how far they moved) instead of computing on the exact rational path");
  command.add_option("--feature", o.feature,
                     "GeoJSON input: which feature of a FeatureCollection to read, by 0-based index N or by a "
                     "property, KEY=VALUE (--feature name=Israel)")
      ->type_name("N|KEY=VALUE")
      ->capture_default_str();
  command.add_option("--path", o.path,
                     "auto: the integer grid where one holds the inputs, else the exact rational path; "
                     "rational: the exact rational path always (slower; for comparison)")
      ->check(CLI::IsMember({"auto", "rational"}))
      ->capture_default_str();
}

namespace {

Error input_error(const std::string& file, std::string message, ErrorCode code) {
  Error e;
  e.code = code;
  e.file = file;
  e.message = std::move(message);
  return e;
}

// Two inputs, one of them a point or a segment: the other's polygons validated in input units.
Result<Inputs> point_or_segment_inputs(Inputs in) {
  const std::size_t k = in.parsed[0].points.empty() ? 1 : 0;
  const ParsedInput& operand = in.parsed[k];
  const ParsedInput& other = in.parsed[1 - k];
  if (!other.points.empty()) {
    return input_error(other.file, "both inputs are points or segments: at least one must be a polygon set",
                       ErrorCode::Unsupported);
  }
  if (other.polygons.empty()) return input_error(other.file, "no polygon in the input", ErrorCode::EmptyRing);
  PointOrSegmentInputs out;
  out.operand_input = k;
  out.operand = {operand.points.front(), operand.points.back()};
  for (std::size_t p = 0; p < other.polygons.size(); ++p) {
    Result<RatPolygonWithHoles> polygon = from_rat_rings(other.polygons[p]);
    if (!polygon) {
      Error e = polygon.error();
      e.file = other.file;
      e.polygon = static_cast<int>(p);
      return e;
    }
    out.polygons.push_back(std::move(polygon).value());
  }
  in.point_or_segment = std::move(out);
  return in;
}

// Maps the parsed inputs of `in` onto one grid (or the rational path) and validates them.
Result<Inputs> map_parsed(Inputs in, const InputOptions& o, const LoadOptions& load, bool print_notes) {
  if (load.allow_point_or_segment && in.parsed.size() == 2 &&
      (!in.parsed[0].points.empty() || !in.parsed[1].points.empty())) {
    return point_or_segment_inputs(std::move(in));
  }
  std::vector<const ParsedInput*> all;
  for (const ParsedInput& p : in.parsed) all.push_back(&p);
  InputMappingOptions options;
  if ((o.scale_option != nullptr && o.scale_option->count() > 0) || o.scale_set) options.grid.scale_exponent = o.scale;
  options.grid.snap = o.snap;
  options.common_offset = load.common_offset;
  std::optional<Stage> mapping_stage;
  mapping_stage.emplace("mapping the inputs onto the grid and validating them");
  auto mapping = map_inputs(all, options);
  mapping_stage.reset();
  if (!mapping) return mapping.error();
  in.mapping = std::move(mapping).value();
  if (in.mapping.path == SumPath::Rational) {
    std::string note = "no integer grid holds the input exactly (" + in.mapping.reason +
                       "); computing on the exact rational path (slower)";
    if (print_notes) std::cerr << "msum: note: " << note << '\n';
    else in.notes.push_back(std::move(note));
  }
  return in;
}

// The ParseOptions for input `name` whose text is `text`: the feature selector resolved to an index
// (GeoJSON inputs only; the others ignore it, as the reader does).
Result<ParseOptions> parse_options_for(std::string_view text, const std::string& name, const std::string& selector) {
  ParseOptions options;
  if (!is_geojson_name(name)) return options;
  auto index = resolve_feature(text, name, selector);
  if (!index) return index.error();
  options.feature = index.value();
  return options;
}

// The whole file, or nothing when it cannot be read (parse_polygon_file then says why).
std::optional<std::string> file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return std::nullopt;
  return text;
}

}  // namespace

Result<Inputs> load_inputs(const std::vector<std::string>& specs, const InputOptions& o, const LoadOptions& load) {
  Stopwatch clock;
  Inputs in;
  if (auto e = check_feature_selector(o.feature)) return *e;
  for (const std::string& spec : specs) {
    const Stage reading("reading " + spec);
    ParseOptions parse_options;
    if (is_index_selector(o.feature)) {
      parse_options.feature = std::stoi(o.feature);
    } else if (is_geojson_name(spec)) {
      // KEY=VALUE needs the properties: the file is read here once more than the reader reads it.
      if (std::optional<std::string> text = file_text(spec)) {
        auto resolved = parse_options_for(*text, spec, o.feature);
        if (!resolved) return resolved.error();
        parse_options = resolved.value();
      }
    }
    auto parsed = parse_polygon_file(spec, parse_options);
    if (!parsed) return parsed.error();
    for (const std::string& note : parsed.value().notes) std::cerr << "msum: note: " << note << '\n';
    in.parsed.push_back(std::move(parsed).value());
  }
  auto mapped = map_parsed(std::move(in), o, load, true);
  if (mapped) mapped.value().ms_read = clock.milliseconds();
  return mapped;
}

Result<Inputs> load_texts(const std::vector<NamedText>& texts, const InputOptions& o, const LoadOptions& load) {
  Stopwatch clock;
  Inputs in;
  if (auto e = check_feature_selector(o.feature)) return *e;
  for (const NamedText& t : texts) {
    if (auto e = check_feature_selector(t.feature.empty() ? o.feature : t.feature)) return *e;
    const Stage reading("reading " + t.name);
    auto parse_options = parse_options_for(t.text, t.name, t.feature.empty() ? o.feature : t.feature);
    if (!parse_options) return parse_options.error();
    auto parsed = parse_polygon_text(t.text, t.name, t.name, parse_options.value());  // the format from the extension
    if (!parsed) return parsed.error();
    for (const std::string& note : parsed.value().notes) in.notes.push_back(note);
    in.parsed.push_back(std::move(parsed).value());
  }
  auto mapped = map_parsed(std::move(in), o, load, false);
  if (mapped) mapped.value().ms_read = clock.milliseconds();
  return mapped;
}

void report_snapping(const Inputs& in) {
  if (in.mapping.path == SumPath::Rational) {
    std::cerr << "msum: not snapped: no grid of at most 10^" << kMaxAutoScaleExponent
              << " holds the input even rounded; computed exactly\n";
    return;
  }
  const GridMapping& g = in.mapping.grid;
  std::cerr << "msum: snapped to the grid of 1/10^" << g.scale_exponent << " input units: ";
  if (g.moved_vertices == 0) {
    std::cerr << "no vertex moved (the input is exact on this grid)\n";
    return;
  }
  std::cerr << g.moved_vertices << (g.moved_vertices == 1 ? " vertex" : " vertices") << " moved, by at most "
            << to_exact_string(g.max_moved) << " (" << to_double_string(g.max_moved) << ") in x or y\n";
}

Error name_operand(Error error, const Inputs& inputs) {
  if (inputs.parsed.size() == 2) {
    if (error.file == "P") error.file = inputs.parsed[0].file;
    else if (error.file == "Q") error.file = inputs.parsed[1].file;
  }
  return error;
}

RatPolygonSet operand_polygons(const Inputs& in, std::size_t i) {
  if (!in.point_or_segment) return input_polygons(in.mapping, i);
  const PointOrSegmentInputs& d = *in.point_or_segment;
  if (i != d.operand_input) return d.polygons;
  return {{d.operand.is_point() ? RatRing{d.operand.a} : RatRing{d.operand.a, d.operand.b}, {}}};
}

}  // namespace msum::cli
