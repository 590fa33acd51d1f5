// SPDX-License-Identifier: Apache-2.0
// Command-line options that choose how a sum is computed (shared by `sum` and `bench`).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "msum/sum.hpp"

namespace msum::cli {

struct MethodOptions {
  std::string method = "auto";
  std::string decomposition;    ///< both inputs
  std::string decomposition_p;  ///< P only
  std::string decomposition_q;  ///< Q only
  std::string direction;        ///< "DX,DY" for slab decompositions
  std::string union_method;     ///< empty: the default union
};

void add_method_options(CLI::App& command, MethodOptions& options);

/// Resolves names into SumOptions; ErrorCode::Unsupported (exit 2) for an unknown name.
Result<SumOptions> to_sum_options(const MethodOptions& options);

/// Parses "DX,DY" into a non-zero integer vector; ErrorCode::Unsupported otherwise.
Result<Point> parse_direction(const std::string& text);

/// Help text listing every decomposition the library offers.
std::string decomposition_names();
/// The names --method and --union accept, comma-separated (for messages).
std::string sum_method_names();
std::string union_method_names();

}  // namespace msum::cli
