// SPDX-License-Identifier: Apache-2.0
// Number text for the writers: exact rationals ("7/2") and shortest round-trip doubles.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "kernel/budget_tick.hpp"
#include "msum/io.hpp"

namespace msum {

std::string to_exact_string(const mpq_class& value) {
  detail::budget_tick();  // one per coordinate written: the writers' check point
  mpq_class v(value);
  v.canonicalize();  // "14/4" -> "7/2", "4/1" -> "4"
  return v.get_str();
}

std::string to_double_string(double value) {
  if (value == 0) value = 0;  // never "-0"
  if (!std::isfinite(value)) return "null";
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) return "null";
  return std::string(buf, end);
}

namespace {

/// The double nearest to `v` (ties to even). mpq_get_d truncates toward zero, which would print
/// 1/10 as 0.09999999999999999; the nearest double is the truncation or its neighbour away from 0.
double nearest_double(const mpq_class& v) {
  detail::budget_tick();
  double toward_zero = v.get_d();
  if (!std::isfinite(toward_zero)) return toward_zero;
  double away = std::nextafter(toward_zero, sgn(v) < 0 ? -HUGE_VAL : HUGE_VAL);
  if (!std::isfinite(away)) return toward_zero;
  mpq_class below_gap = abs(v - mpq_class(toward_zero));
  mpq_class above_gap = abs(mpq_class(away) - v);
  int c = cmp(below_gap, above_gap);
  if (c != 0) return c < 0 ? toward_zero : away;
  std::int64_t bits = 0;
  std::memcpy(&bits, &toward_zero, sizeof bits);
  return (bits & 1) == 0 ? toward_zero : away;
}

}  // namespace

std::string to_double_string(const mpq_class& value) { return to_double_string(nearest_double(value)); }

}  // namespace msum
