// SPDX-License-Identifier: Apache-2.0
// Sum, decomposition and Boolean operation on loaded inputs, and their --format json text.
#include "operations.hpp"

#include <optional>

#include "msum/budget.hpp"

namespace msum::cli {

Result<SumResult> compute_sum(const Inputs& in, const SumOptions& options) {
  if (in.point_or_segment) return minkowski_sum(in.point_or_segment->polygons, in.point_or_segment->operand, options);
  auto result = sum_inputs(in.mapping, options);
  if (!result) return name_operand(result.error(), in);
  return result;
}

std::string sum_json(const SumResult& r) {
  return write_json(r.polygons, &r.stats, r.has_tight_set ? &r.tight : nullptr);
}

Result<DecomposeOutcome> compute_decompose(const Inputs& in, const DecompositionOptions& options) {
  Result<Decomposition> decomposition = Decomposition{};
  {
    const Stage stage("decomposing " + in.parsed[0].file);
    if (in.mapping.path == SumPath::Rational) {
      // No grid holds the inputs: the exact rational slab (pieces already in input units).
      decomposition = decompose_rational(in.mapping.exact[0], options);
    } else if (in.parsed.size() < 2) {
      decomposition = decompose(in.mapping.sets[0], options);
    } else if (auto both = decompose_mixed(in.mapping.sets[0], in.mapping.sets[1])) {
      decomposition = std::move(both.value().p);
    } else {
      decomposition = both.error();
    }
  }
  if (!decomposition) {
    Error e = decomposition.error();
    if (e.file.empty() || e.file == "P") e.file = in.parsed[0].file;  // the library does not know file names
    if (e.file == "Q" && in.parsed.size() > 1) e.file = in.parsed[1].file;
    return e;
  }
  const Decomposition& d = decomposition.value();
  if (in.mapping.path == SumPath::Rational) return DecomposeOutcome{d.pieces, d.metrics};
  return DecomposeOutcome{input_units(in.mapping, 0)(d.pieces), d.metrics};
}

std::string decompose_json(const DecomposeOutcome& outcome) { return write_pieces_json(outcome.pieces, &outcome.metrics); }

std::string boolean_json(const BooleanResult& r) { return write_json(r.polygons, nullptr, &r.degenerate); }

}  // namespace msum::cli
