// SPDX-License-Identifier: Apache-2.0
// Reading the input files of a command onto one exact grid (or the rational path) with the
// library's map_inputs; results come back from the library in input units.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "msum/io.hpp"
#include "msum/sum.hpp"

namespace msum::cli {

struct InputOptions {
  int scale = 0;
  CLI::Option* scale_option = nullptr;  ///< set by add_input_options; counts whether --scale was given
  bool scale_set = false;               ///< --scale given by other means (msum serve's "scale" option)
  bool snap = false;
  std::string feature = "0";  ///< --feature SEL: N (0-based) or KEY=VALUE (feature_select.hpp)
  std::string path = "auto";  ///< --path: auto (grid where one fits) or rational (force the slow path)
};

/// --scale, --snap, --feature and --path.
void add_input_options(CLI::App& command, InputOptions& options);

/// A sum with an operand without interior (LoadOptions::allow_point_or_segment): that operand
/// and the other input's polygons, validated, both in input units (no grid: the exact path).
struct PointOrSegmentInputs {
  std::size_t operand_input = 0;  ///< which input is the point or segment (the other has the polygons)
  PointOrSegment operand;
  RatPolygonSet polygons;
};

struct Inputs {
  std::vector<ParsedInput> parsed;
  InputMapping mapping;  ///< one mapping for all inputs (their sum lives on one grid); empty with point_or_segment
  std::optional<PointOrSegmentInputs> point_or_segment;  ///< set when one input is a point or a segment
  double ms_read = 0;    ///< parsing, grid choice and validation
  /// What the readers repaired and why the rational path was taken, one sentence each (load_texts
  /// collects them; load_inputs prints them on stderr as notes instead).
  std::vector<std::string> notes;
};

struct LoadOptions {
  bool common_offset = false;  ///< msum boolean: one translation for both inputs
  /// msum sum: one of two inputs may be a point or a segment (then Inputs::point_or_segment, no mapping).
  bool allow_point_or_segment = false;
};

/// Reads every spec, maps them all at once (map_inputs) and validates. Errors name the file. On
/// the rational path, tells why on stderr as a note.
Result<Inputs> load_inputs(const std::vector<std::string>& specs, const InputOptions& options,
                           const LoadOptions& load = {});

/// One input given as text (msum serve): its file name (whose extension names the format, as for
/// a file; no ":K" selector), its contents, and its own feature selector (empty: the options').
struct NamedText {
  std::string name;
  std::string text;
  std::string feature;
};

/// load_inputs for texts already in memory: nothing is read from the file system, and notes are
/// collected in Inputs::notes instead of printed.
Result<Inputs> load_texts(const std::vector<NamedText>& texts, const InputOptions& options,
                          const LoadOptions& load = {});

/// Input i's polygons in input units; a point or a segment operand as a ring of one or two vertices.
RatPolygonSet operand_polygons(const Inputs& inputs, std::size_t i);

/// True when --path rational asks for the exact rational path.
inline bool force_rational(const InputOptions& options) { return options.path == "rational"; }

/// An error of minkowski_sum about operand "P" or "Q", renamed after that input's file.
Error name_operand(Error error, const Inputs& inputs);

/// With --snap: tells on stderr how far snapping moved the input.
void report_snapping(const Inputs& inputs);

}  // namespace msum::cli
