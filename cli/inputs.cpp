// SPDX-License-Identifier: Apache-2.0
// Loads command inputs: parse each file, one choose_grid call for all, validate into PolygonSets.
#include "inputs.hpp"

#include <iostream>

#include "stopwatch.hpp"

namespace msum::cli {

void add_input_options(CLI::App& command, InputOptions& o) {
  o.scale_option = command.add_option("--scale", o.scale,
                                      "Multiply input coordinates by 10^K to put them on the integer grid "
                                      "(default: the smallest K that makes every coordinate exact)")
                       ->type_name("K")
                       ->check(CLI::Range(0, kMaxScaleExponent));
  command.add_flag("--snap", o.snap,
                   "Round coordinates that are not exact at the chosen scale to the nearest grid point "
                   "(and report how far they moved) instead of failing with exit status 4");
  command.add_option("--feature", o.feature, "GeoJSON input: which feature of a FeatureCollection to read (0-based)")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

Result<Inputs> load_inputs(const std::vector<std::string>& specs, const InputOptions& o) {
  Stopwatch clock;
  Inputs in;
  ParseOptions parse_options;
  parse_options.feature = o.feature;
  for (const std::string& spec : specs) {
    auto parsed = parse_polygon_file(spec, parse_options);
    if (!parsed) return parsed.error();
    for (const std::string& note : parsed.value().notes) std::cerr << "msum: note: " << note << '\n';
    in.parsed.push_back(std::move(parsed).value());
  }
  std::vector<const ParsedInput*> all;
  for (const ParsedInput& p : in.parsed) all.push_back(&p);
  GridOptions grid_options;
  if (o.scale_option != nullptr && o.scale_option->count() > 0) grid_options.scale_exponent = o.scale;
  grid_options.snap = o.snap;
  auto grid = choose_grid(all, grid_options);
  if (!grid) return grid.error();
  in.grid = grid.value();
  for (const ParsedInput& p : in.parsed) {
    auto set = to_polygon_set(p, in.grid);
    if (!set) return set.error();
    in.sets.push_back(std::move(set).value());
  }
  in.ms_read = clock.milliseconds();
  return in;
}

void report_snapping(const Inputs& in) {
  const GridMapping& g = in.grid;
  std::cerr << "msum: snapped to the grid of 1/10^" << g.scale_exponent << " input units: ";
  if (g.moved_vertices == 0) {
    std::cerr << "no vertex moved (the input is exact on this grid)\n";
    return;
  }
  std::cerr << g.moved_vertices << (g.moved_vertices == 1 ? " vertex" : " vertices") << " moved, by at most "
            << to_exact_string(g.max_moved) << " (" << to_double_string(g.max_moved) << ") in x or y\n";
}

std::size_t hole_count(const PolygonSet& set) {
  std::size_t n = 0;
  for (const PolygonWithHoles& p : set.polygons()) n += p.holes().size();
  return n;
}

std::vector<RatPolygonWithHoles> to_input_units(const PolygonSet& set, int scale_exponent) {
  std::vector<RatPolygonWithHoles> out;
  for (const PolygonWithHoles& p : set.polygons()) out.push_back(to_rat(p));
  return unscale(std::move(out), scale_exponent);
}

std::vector<RatRing> to_input_units(std::vector<RatRing> rings, int scale_exponent) {
  for (RatRing& r : rings) r = unscale(std::move(r), scale_exponent);
  return rings;
}

std::vector<std::pair<RatPoint, RatPoint>> to_input_units(const std::vector<std::pair<RatPoint, RatPoint>>& edges,
                                                          int scale_exponent) {
  std::vector<std::pair<RatPoint, RatPoint>> out;
  out.reserve(edges.size());
  for (const auto& [a, b] : edges) {
    RatRing both = unscale(RatRing{a, b}, scale_exponent);
    out.emplace_back(both[0], both[1]);
  }
  return out;
}

Error name_operand(Error error, const Inputs& inputs) {
  if (inputs.parsed.size() == 2) {
    if (error.file == "P") error.file = inputs.parsed[0].file;
    else if (error.file == "Q") error.file = inputs.parsed[1].file;
  }
  return error;
}

}  // namespace msum::cli
