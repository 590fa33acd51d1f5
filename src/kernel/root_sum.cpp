// SPDX-License-Identifier: Apache-2.0
// Exact sums of square roots ("root sums"): square-free forms, canonical merging, certified sign
// evaluation, and the comparison of two sums of two square roots of rationals.
//
// Used by the length-optimal decompositions (paper Appendix A.1-A.3, and the min-length
// angle-bisector variants of section 5.3), whose costs are total lengths of diagonals.
// Steps of compare(A, B), i.e. of the sign of D = A - B = sum_i c_i sqrt(a_i):
// (1) a double evaluation with a forward error bound decides unless |D| is tiny;
// (2) each a_i is written s_i^2 f_i with f_i square-free (square_free_form) and terms with equal
//     f are merged; if every merged coefficient is zero, D = 0 (square roots of distinct
//     square-free integers are linearly independent over Q);
// (3) otherwise D != 0, and a fixed-point evaluation with floor square roots at p = 128, 256, ...
//     bits, whose error is below the sum of |C_f|, runs until that bound proves the sign.
// Complexity: step (2) is O(k log k) after the factorisations; a factorisation divides by the
// primes up to the cube root of what is left (at most 2^22, about 3 * 10^5 divisions, for the
// largest radicands below 2^66; a few hundred for coordinates below 10^4) and is cached.
// Integer arithmetic only (__int128, GMP); doubles only in the certified filters. Counted: a
// sign decided in step (1) as filtered, otherwise as exact.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "kernel/counting.hpp"
#include "msum/error.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum {

namespace {

using detail::Int128;
using detail::UInt128;

constexpr double kUnit = 0x1p-53;  // unit roundoff of double

// Primes below `limit` by the sieve of Eratosthenes.
std::vector<std::uint32_t> sieve(std::uint32_t limit) {
  std::vector<bool> composite(limit, false);
  std::vector<std::uint32_t> primes;
  for (std::uint32_t i = 2; i < limit; ++i) {
    if (composite[i]) continue;
    primes.push_back(i);
    for (std::uint64_t j = std::uint64_t{i} * i; j < limit; j += i) composite[j] = true;
  }
  return primes;
}

// Primes below 2^11 (enough for radicands below 2^33) and below 2^22 + 1 (below 2^66), each
// built once, the large table only when a radicand needs it.
constexpr std::uint32_t kSmallPrimeLimit = 1u << 11;
const std::vector<std::uint32_t>& small_primes() {
  static const std::vector<std::uint32_t> primes = sieve(kSmallPrimeLimit);
  return primes;
}
const std::vector<std::uint32_t>& large_primes() {
  static const std::vector<std::uint32_t> primes = sieve((1u << 22) + 2);
  return primes;
}

bool cube_exceeds(std::uint64_t p, UInt128 rest) { return UInt128{p} * p * p > rest; }

bool divisible(UInt128 rest, std::uint32_t p) {
  if ((rest >> 64) == 0) return static_cast<std::uint64_t>(rest) % p == 0;
  return rest % p == 0;
}

// Divides every factor p out of `rest`, moving p^(e/2) into s and p^(e mod 2) into f.
void divide_out(UInt128& rest, std::uint32_t p, UInt128& f, std::uint64_t& s) {
  int e = 0;
  while (divisible(rest, p)) {
    rest /= p;
    ++e;
  }
  for (int k = 0; k < e / 2; ++k) s *= p;
  if (e % 2 == 1) f *= p;
}

SquareFreeForm compute_square_free_form(UInt128 a) {
  if (a == 0) return {0, 0};
  const std::uint64_t root = integer_sqrt(a);
  if (UInt128{root} * root == a) return {1, root};
  UInt128 rest = a, f = 1;
  std::uint64_t s = 1;
  int twos = 0;
  while ((rest & 1) == 0) {
    rest >>= 1;
    ++twos;
  }
  s <<= twos / 2;
  if (twos % 2 == 1) f = 2;
  // Invariant: rest has no prime factor below the current p. Once p^3 > rest, rest has at most
  // two prime factors.
  bool done = false;
  for (std::uint32_t p : small_primes()) {
    if (p == 2) continue;
    if (cube_exceeds(p, rest)) {
      done = true;
      break;
    }
    divide_out(rest, p, f, s);
  }
  if (!done) {
    for (std::uint32_t p : large_primes()) {
      if (p < kSmallPrimeLimit) continue;
      if (cube_exceeds(p, rest)) {
        done = true;
        break;
      }
      divide_out(rest, p, f, s);
    }
  }
  MSUM_CHECK(done);  // rest < 2^66 and the table reaches its cube root
  if (rest > 1) {
    const std::uint64_t q = integer_sqrt(rest);
    if (UInt128{q} * q == rest) {
      s *= q;
    } else {
      f *= rest;
    }
  }
  return {f, s};
}

struct Hash128 {
  std::size_t operator()(UInt128 v) const {
    const std::uint64_t lo = static_cast<std::uint64_t>(v), hi = static_cast<std::uint64_t>(v >> 64);
    return std::hash<std::uint64_t>()(lo * 0x9E3779B97F4A7C15ull ^ (hi + 0x632BE59BD9B4E019ull));
  }
};

mpz_class to_mpz_unsigned(UInt128 v) {
  mpz_class hi(static_cast<unsigned long>(static_cast<std::uint64_t>(v >> 64)));
  mpz_class lo(static_cast<unsigned long>(static_cast<std::uint64_t>(v)));
  return (hi << 64) + lo;
}

double to_double(Int128 v) { return static_cast<double>(v); }

std::string u128_string(UInt128 v) {
  if (v == 0) return "0";
  std::string s;
  while (v > 0) {
    s.push_back(static_cast<char>('0' + static_cast<int>(v % 10)));
    v /= 10;
  }
  return {s.rbegin(), s.rend()};
}

std::string i128_string(Int128 v) {
  return v < 0 ? "-" + u128_string(static_cast<UInt128>(-v)) : u128_string(static_cast<UInt128>(v));
}

// Sign of sum C sqrt(f) over canonical terms (non-empty, so non-zero): fixed point at p bits,
// p = 128, 256, ...; each floor square root errs by less than 1, so the error is below sum |C|.
Sign sign_of_canonical(const std::vector<RootSum::Term>& canonical) {
  mpz_class bound = 0;
  for (const RootSum::Term& t : canonical) bound += abs(detail::to_mpz(t.coef));
  for (unsigned long bits = 128;; bits *= 2) {
    mpz_class total = 0;
    for (const RootSum::Term& t : canonical) {
      mpz_class scaled = to_mpz_unsigned(t.radicand) << (2 * bits);
      mpz_class root;
      mpz_sqrt(root.get_mpz_t(), scaled.get_mpz_t());
      total += detail::to_mpz(t.coef) * root;
    }
    if (abs(total) >= bound) return sign_of(total);
  }
}

}  // namespace

std::uint64_t integer_sqrt(UInt128 a) {
  if (a == 0) return 0;
  std::uint64_t r = static_cast<std::uint64_t>(std::sqrt(static_cast<long double>(a)));
  if (r == 0) r = 1;
  // One Newton step from the estimate, then exact correction.
  r = static_cast<std::uint64_t>((UInt128{r} + a / r) / 2);
  while (UInt128{r} * r > a) --r;
  while (UInt128{r + 1} * (r + 1) <= a) ++r;
  return r;
}

std::optional<std::uint64_t> exact_integer_sqrt(UInt128 a) {
  const std::uint64_t r = integer_sqrt(a);
  if (UInt128{r} * r == a) return r;
  return std::nullopt;
}

SquareFreeForm square_free_form(UInt128 a) {
  thread_local std::unordered_map<UInt128, SquareFreeForm, Hash128> cache;
  auto it = cache.find(a);
  if (it != cache.end()) return it->second;
  if (cache.size() > (1u << 20)) cache.clear();
  const SquareFreeForm form = compute_square_free_form(a);
  cache.emplace(a, form);
  return form;
}

RootSum RootSum::sqrt_of(UInt128 a) {
  RootSum s;
  s.add(1, a);
  return s;
}

RootSum RootSum::length(const Point& p, const Point& q) { return sqrt_of(squared_distance(p, q)); }

void RootSum::add(Int128 coef, UInt128 radicand) {
  if (coef != 0 && radicand != 0) terms_.push_back({coef, radicand});
}

RootSum& RootSum::operator+=(const RootSum& other) {
  terms_.insert(terms_.end(), other.terms_.begin(), other.terms_.end());
  return *this;
}

RootSum& RootSum::operator-=(const RootSum& other) {
  for (const Term& t : other.terms_) terms_.push_back({-t.coef, t.radicand});
  return *this;
}

RootSum& RootSum::operator*=(Int128 k) {
  if (k == 0) {
    terms_.clear();
  } else {
    for (Term& t : terms_) t.coef *= k;
  }
  return *this;
}

double RootSum::approx() const {
  double total = 0;
  for (const Term& t : terms_) total += to_double(t.coef) * std::sqrt(static_cast<double>(t.radicand));
  return total;
}

std::vector<RootSum::Term> canonical_terms(const std::vector<RootSum::Term>& terms) {
  std::vector<RootSum::Term> out;
  out.reserve(terms.size());
  for (const RootSum::Term& t : terms) {
    if (t.coef == 0 || t.radicand == 0) continue;
    const SquareFreeForm form = square_free_form(t.radicand);
    out.push_back({t.coef * static_cast<Int128>(form.s), form.f});
  }
  std::sort(out.begin(), out.end(), [](const RootSum::Term& a, const RootSum::Term& b) { return a.radicand < b.radicand; });
  std::size_t k = 0;
  for (std::size_t i = 0; i < out.size();) {
    RootSum::Term merged = out[i];
    std::size_t j = i + 1;
    while (j < out.size() && out[j].radicand == merged.radicand) merged.coef += out[j++].coef;
    if (merged.coef != 0) out[k++] = merged;
    i = j;
  }
  out.resize(k);
  return out;
}

Sign RootSum::sign() const {
  // (1) Filter: each term c sqrt(a) is computed with relative error below 4u (conversions of c
  // and a, the square root, the product); summing k terms adds at most (k - 1) u times the sum
  // of magnitudes. (k + 8) 2^-52 covers both with a margin, and the rounding of the bound too.
  double total = 0, magnitude = 0;
  for (const Term& t : terms_) {
    const double v = to_double(t.coef) * std::sqrt(static_cast<double>(t.radicand));
    total += v;
    magnitude += std::fabs(v);
  }
  const double bound = (static_cast<double>(terms_.size()) + 8) * 2 * kUnit * magnitude;
  if (total > bound || total < -bound) {
    detail::count_filtered();
    return total > 0 ? Sign::Positive : Sign::Negative;
  }
  // (2) Canonical form; (3) certified fixed point.
  detail::count_exact();
  const std::vector<Term> canonical = canonical_terms(terms_);
  if (canonical.empty()) return Sign::Zero;
  return sign_of_canonical(canonical);
}

Sign compare(const RootSum& a, const RootSum& b) { return (a - b).sign(); }

std::string RootSum::to_string() const {
  const std::vector<Term> canonical = canonical_terms(terms_);
  if (canonical.empty()) return "0";
  std::string s;
  for (const Term& t : canonical) {
    if (!s.empty()) s += " + ";
    s += i128_string(t.coef) + "*sqrt(" + u128_string(t.radicand) + ")";
  }
  return s;
}

// ---- Rational coefficients, radicands of any size -------------------------------------------

std::vector<RationalRootTerm> to_rational_terms(const RootSum& sum) {
  std::vector<RationalRootTerm> out;
  for (const RootSum::Term& t : sum.terms()) out.push_back({mpq_class(detail::to_mpz(t.coef)), to_mpz_unsigned(t.radicand)});
  return out;
}

RationalRootTerm root_term(const mpq_class& v, const mpq_class& q) {
  // sqrt(n / d) = sqrt(n d) / d.
  return {q / mpq_class(v.get_den()), mpz_class(v.get_num() * v.get_den())};
}

RationalRootTerm length_term(const RatPoint& a, const RatPoint& b) {
  const mpq_class sq = squared_distance(a, b);
  return {mpq_class(1, sq.get_den()), sq.get_num() * sq.get_den()};
}

namespace {

// Steps (2) and (3) of sign_of_root_sum: exact, uncounted.
Sign exact_sign_of_root_sum(const std::vector<RationalRootTerm>& terms) {
  // (2) Square classes: sqrt(a) = (sqrt(a r) / r) sqrt(r) when a r is a perfect square.
  struct Class {
    mpz_class rep;
    mpq_class coef;
  };
  std::vector<Class> classes;
  for (const RationalRootTerm& t : terms) {
    if (sgn(t.coef) == 0 || sgn(t.radicand) == 0) continue;
    bool merged = false;
    for (Class& c : classes) {
      mpz_class product = t.radicand * c.rep;
      if (mpz_perfect_square_p(product.get_mpz_t()) != 0) {
        mpz_class root;
        mpz_sqrt(root.get_mpz_t(), product.get_mpz_t());
        mpq_class factor(root, c.rep);
        factor.canonicalize();
        c.coef += t.coef * factor;
        merged = true;
        break;
      }
    }
    if (!merged) classes.push_back({t.radicand, t.coef});
  }
  classes.erase(std::remove_if(classes.begin(), classes.end(), [](const Class& c) { return sgn(c.coef) == 0; }),
                classes.end());
  if (classes.empty()) return Sign::Zero;
  // (3) Fixed point: |sum q sqrt(r) 2^p - sum q floor(sqrt(r 4^p))| < sum |q|.
  mpq_class bound = 0;
  for (const Class& c : classes) bound += abs(c.coef);
  for (unsigned long bits = 128;; bits *= 2) {
    mpq_class value = 0;
    for (const Class& c : classes) {
      mpz_class scaled = c.rep << (2 * bits);
      mpz_class root;
      mpz_sqrt(root.get_mpz_t(), scaled.get_mpz_t());
      value += c.coef * mpq_class(root);
    }
    if (abs(value) >= bound) return sign_of(value);
  }
}

bool double_filter_applies(const mpq_class& v, double d) { return sgn(v) == 0 || (d > 1e-280 && d < 1e280); }

}  // namespace

Sign sign_of_root_sum(const std::vector<RationalRootTerm>& terms) {
  // (1) Filter, as in RootSum::sign (mpq_get_d and mpz_get_d truncate: relative error < 2u);
  // skipped when a radicand is beyond the double range.
  double total = 0, magnitude = 0;
  bool finite = true;
  for (const RationalRootTerm& t : terms) {
    const double r = t.radicand.get_d();
    const double v = t.coef.get_d() * std::sqrt(r);
    finite = finite && std::isfinite(v);
    total += v;
    magnitude += std::fabs(v);
  }
  if (finite) {
    const double bound = (static_cast<double>(terms.size()) + 12) * 2 * kUnit * magnitude;
    if (total > bound || total < -bound) {
      detail::count_filtered();
      return total > 0 ? Sign::Positive : Sign::Negative;
    }
  }
  detail::count_exact();
  return exact_sign_of_root_sum(terms);
}

Sign compare_root_sums(const mpq_class& p, const mpq_class& q, const mpq_class& r, const mpq_class& s) {
  const double fp = p.get_d(), fq = q.get_d(), fr = r.get_d(), fs = s.get_d();
  if (double_filter_applies(p, fp) && double_filter_applies(q, fq) && double_filter_applies(r, fr) &&
      double_filter_applies(s, fs)) {
    const double a = std::sqrt(fp), b = std::sqrt(fq), c = std::sqrt(fr), d = std::sqrt(fs);
    const double diff = (a + b) - (c + d);
    const double bound = 0x1p-45 * (a + b + c + d);
    if (diff > bound || diff < -bound) {
      detail::count_filtered();
      return diff > 0 ? Sign::Positive : Sign::Negative;
    }
  }
  // The four terms' own filter would repeat the one above; go to the exact steps at once.
  detail::count_exact();
  return exact_sign_of_root_sum({root_term(p, 1), root_term(q, 1), root_term(r, -1), root_term(s, -1)});
}

}  // namespace msum
