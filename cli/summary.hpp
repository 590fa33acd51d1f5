// SPDX-License-Identifier: Apache-2.0
// The one-screen human summary of `msum sum` (printed on stderr).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "inputs.hpp"
#include "msum/sum.hpp"

namespace msum::cli {

struct SumSummary {
  std::vector<std::string> specs;
  const Inputs* inputs = nullptr;
  const SumOptions* options = nullptr;
  const SumStats* stats = nullptr;
  const std::vector<RatPolygonWithHoles>* output = nullptr;  ///< in input units
  const TightSet* tight = nullptr;                            ///< when computed (--tight)
  double ms_read = 0, ms_sum = 0, ms_write = 0;
};

void print_summary(std::ostream& out, const SumSummary& s);

}  // namespace msum::cli
