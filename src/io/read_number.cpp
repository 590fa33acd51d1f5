// SPDX-License-Identifier: Apache-2.0
// Exact number tokens (integers, p/q, decimals with exponent) to mpq_class, and reader errors.
#include <cctype>

#include "io/read_internal.hpp"
#include "kernel/budget_tick.hpp"

namespace msum::detail {

namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

mpz_class power_of_ten(unsigned long k) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, k);
  return p;
}

}  // namespace

std::string token_excerpt(std::string_view token) {
  if (token.size() <= 40) return std::string(token);
  return std::string(token.substr(0, 24)) + "... (" + std::to_string(token.size()) + " characters)";
}

ExactNumber parse_exact_number(std::string_view s) {
  detail::budget_tick();  // one per coordinate read: the readers' check point
  ExactNumber out;
  std::size_t digits_in_token = 0;
  for (char c : s) digits_in_token += std::isdigit(static_cast<unsigned char>(c)) ? 1 : 0;
  auto too_long = [&] {
    out.problem = "a number of more than " + std::to_string(kMaxNumberDigits) + " digits, beyond what msum represents";
    out.code = ErrorCode::OutOfRange;
    return out;
  };
  bool negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (auto slash = s.find('/'); slash != std::string_view::npos) {
    std::string_view num = s.substr(0, slash), den = s.substr(slash + 1);
    if (!all_digits(num) || !all_digits(den)) {
      out.problem = "not a number";
      return out;
    }
    if (digits_in_token > kMaxNumberDigits) return too_long();
    mpz_class d(std::string(den), 10);
    if (d == 0) {
      out.problem = "zero denominator";
      return out;
    }
    mpq_class q(mpz_class(std::string(num), 10), d);
    q.canonicalize();
    out.value = negative ? mpq_class(-q) : q;
    return out;
  }
  // Decimal: int-part [. frac-part] [e exponent], with at least one digit in the mantissa.
  std::size_t e = s.find_first_of("eE");
  std::string_view mantissa = s.substr(0, e);
  long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view ex = s.substr(e + 1);
    bool ex_negative = false;
    if (!ex.empty() && (ex[0] == '-' || ex[0] == '+')) {
      ex_negative = ex[0] == '-';
      ex.remove_prefix(1);
    }
    if (!all_digits(ex)) {
      out.problem = "not a number";
      return out;
    }
    if (ex.size() > 4 || std::stol(std::string(ex)) > 1000) {
      out.problem = "exponent beyond +-1000, beyond what msum represents";
      out.code = ErrorCode::OutOfRange;
      return out;
    }
    exponent = std::stol(std::string(ex));
    if (ex_negative) exponent = -exponent;
  }
  std::size_t dot = mantissa.find('.');
  std::string_view int_part = mantissa.substr(0, dot);
  std::string_view frac_part = dot == std::string_view::npos ? std::string_view{} : mantissa.substr(dot + 1);
  if ((int_part.empty() && frac_part.empty()) || (!int_part.empty() && !all_digits(int_part)) ||
      (!frac_part.empty() && !all_digits(frac_part))) {
    out.problem = "not a number";
    return out;
  }
  if (int_part.size() + frac_part.size() > kMaxNumberDigits) return too_long();
  std::string digits = std::string(int_part) + std::string(frac_part);
  mpz_class m(digits, 10);
  exponent -= static_cast<long>(frac_part.size());
  mpq_class q = exponent >= 0 ? mpq_class(m * power_of_ten(static_cast<unsigned long>(exponent)))
                              : mpq_class(m, power_of_ten(static_cast<unsigned long>(-exponent)));
  q.canonicalize();
  out.value = negative ? mpq_class(-q) : q;
  return out;
}

Error read_error(const std::string& file, std::string message, int polygon, int ring, int vertex, ErrorCode code) {
  Error e;
  e.code = code;
  e.message = std::move(message);
  e.file = file;
  e.polygon = polygon;
  e.ring = ring;
  e.vertex = vertex;
  return e;
}

bool drop_closing_vertex(RatRing& ring) {
  if (ring.size() < 2) return true;
  if (!(ring.front() == ring.back())) return false;
  ring.pop_back();
  return true;
}

}  // namespace msum::detail
