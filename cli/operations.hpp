// SPDX-License-Identifier: Apache-2.0
// The computations of `sum`, `decompose` and `boolean` on loaded inputs, and the exact JSON each
// prints with --format json: shared by those commands and by `msum serve`'s API.
#pragma once

#include <string>
#include <vector>

#include "inputs.hpp"
#include "msum/boolean.hpp"
#include "msum/decompose.hpp"
#include "msum/io.hpp"

namespace msum::cli {

/// inputs 0 + 1 in input units; errors about "P" / "Q" name the input's file.
Result<SumResult> compute_sum(const Inputs& inputs, const SumOptions& options);
/// What `msum sum --format json` prints: polygons, exact area, the tight set when computed, stats.
std::string sum_json(const SumResult& result);

struct DecomposeOutcome {
  std::vector<ConvexPiece> pieces;  ///< in input units
  DecompositionMetrics metrics;
};
/// Input 0 decomposed; with a second input (--with, method mixed) for the mixed cost of 0 + 1.
/// Inputs that no grid holds take the exact rational slab (decompose_rational; other methods
/// exit 4 there). Errors name the input's file.
Result<DecomposeOutcome> compute_decompose(const Inputs& inputs, const DecompositionOptions& options);
/// What `msum decompose --format json` prints: the pieces exactly and the metrics.
std::string decompose_json(const DecomposeOutcome& outcome);

/// What `msum boolean --format json` prints: the polygons, exact area and the degenerate parts.
std::string boolean_json(const BooleanResult& result);

}  // namespace msum::cli
