// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the kernel tests: the seed of the randomised tests and exact powers of two.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <cstdlib>

namespace msum::kernel_test {

/// The base seed of the randomised kernel tests: MSUM_TEST_SEED if set, else a fixed one.
inline std::uint64_t test_seed() {
  if (const char* s = std::getenv("MSUM_TEST_SEED")) return std::strtoull(s, nullptr, 10);
  return 20240611;
}

/// 2^e exactly, for any integer e.
inline mpq_class pow2(int e) {
  if (e >= 0) return mpq_class(mpz_class(1) << e);
  return mpq_class(mpz_class(1), mpz_class(1) << -e);
}

}  // namespace msum::kernel_test
