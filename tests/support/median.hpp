// SPDX-License-Identifier: Apache-2.0
// Test and benchmark support: the median of timings (0 for none), as the comparison programs report it.
#pragma once

#include <algorithm>
#include <vector>

namespace msum::test {

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace msum::test
