// SPDX-License-Identifier: Apache-2.0
// Fuzz target: the .dat reader (CGAL format), the grid mapping and validation (read_target.hpp).
#include "read_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return msum::fuzz::read_target(data, size, ".dat");
}
