// SPDX-License-Identifier: Apache-2.0
// Loads command inputs: parse each file, one choose_grid call for all, validate into PolygonSets.
#include "inputs.hpp"

#include <iostream>
#include <optional>

#include "msum/budget.hpp"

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
  command.add_option("--feature", o.feature, "GeoJSON input: which feature of a FeatureCollection to read (0-based)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--path", o.path,
                     "auto: the integer grid where one holds the inputs, else the exact rational path; "
                     "rational: the exact rational path always (slower; for comparison)")
      ->check(CLI::IsMember({"auto", "rational"}))
      ->capture_default_str();
}

namespace {

// Maps the parsed inputs of `in` onto one grid (or the rational path) and validates them.
Result<Inputs> map_parsed(Inputs in, const InputOptions& o, const LoadOptions& load, bool print_notes) {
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

}  // namespace

Result<Inputs> load_inputs(const std::vector<std::string>& specs, const InputOptions& o, const LoadOptions& load) {
  Stopwatch clock;
  Inputs in;
  ParseOptions parse_options;
  parse_options.feature = o.feature;
  for (const std::string& spec : specs) {
    const Stage reading("reading " + spec);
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
  for (const NamedText& t : texts) {
    const Stage reading("reading " + t.name);
    auto parsed = parse_polygon_text(t.text, t.name, t.name);  // the format from the name's extension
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

}  // namespace msum::cli
