// SPDX-License-Identifier: Apache-2.0
// Reading the input files of a command onto one common grid, and mapping results back to input units.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "msum/io.hpp"

namespace msum::cli {

struct InputOptions {
  int scale = 0;
  CLI::Option* scale_option = nullptr;  ///< set by add_input_options; counts whether --scale was given
  bool snap = false;
  int feature = 0;
};

/// --scale, --snap and --feature.
void add_input_options(CLI::App& command, InputOptions& options);

struct Inputs {
  std::vector<ParsedInput> parsed;
  std::vector<PolygonSet> sets;  ///< on the grid, validated; one per input spec
  GridMapping grid;              ///< one mapping for all inputs (their sum lives on one grid)
  double ms_read = 0;            ///< parsing, grid choice and validation
};

/// Reads every spec, chooses ONE grid for all of them and validates. Errors name the file.
Result<Inputs> load_inputs(const std::vector<std::string>& specs, const InputOptions& options);

/// An error of minkowski_sum about operand "P" or "Q", renamed after that input's file.
Error name_operand(Error error, const Inputs& inputs);

/// With --snap: tells on stderr how far snapping moved the input.
void report_snapping(const Inputs& inputs);

/// Vertices and holes of an input set, for summaries.
std::size_t hole_count(const PolygonSet& set);

/// Grid results back in the units of the input files.
std::vector<RatPolygonWithHoles> to_input_units(const PolygonSet& set, int scale_exponent);
std::vector<RatRing> to_input_units(std::vector<RatRing> rings, int scale_exponent);
std::vector<std::pair<RatPoint, RatPoint>> to_input_units(const std::vector<std::pair<RatPoint, RatPoint>>& edges,
                                                          int scale_exponent);

}  // namespace msum::cli
