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
  bool exact_area = false;  ///< --exact-area: print the area's exact p/q however long it is
};

/// Longest exact area text (p/q) that the summary prints without --exact-area.
inline constexpr std::size_t kMaxSummaryAreaChars = 40;

/// "9/16 = 0.5625" when the exact text is short or `exact` is set; otherwise the nearest double
/// and the digit counts, e.g. "5.2e+2699 (exact p/q of 2,700 + 1 digits; --exact-area prints it)".
std::string describe_area(const mpq_class& area, bool exact);

void print_summary(std::ostream& out, const SumSummary& s);

}  // namespace msum::cli
