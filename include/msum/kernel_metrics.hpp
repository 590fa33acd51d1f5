// SPDX-License-Identifier: Apache-2.0
// Exact metric arithmetic of the kernel: squared distances, ring areas and orientations, small
// constructions (midpoint, perpendicular) and exact sums of square roots ("root sums").
//
// Part of the kernel module (src/kernel/metrics.cpp, src/kernel/root_sum.cpp): the arithmetic
// that the decompositions and the polygon module need beyond kernel.hpp's predicates. Each entry
// states its degree, when the fixed-width path applies and when it falls back to GMP. Predicates
// (functions returning a Sign) count into the active KernelCounters like those of kernel.hpp:
// `filtered` when the __int128 path or a certified double filter decides, `exact` when GMP does.
// Functions on grid Points alone are exact outright in __int128 and, like orientation(Point...),
// are not counted. Constructions of values (areas, squared distances) are not counted either.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "msum/kernel.hpp"

namespace msum {

namespace detail {
__extension__ typedef unsigned __int128 UInt128;
}  // namespace detail

// ---- Grid points ---------------------------------------------------------------------------

/// |p - q|^2. Degree 2 in __int128: for |c| < 2^62 the differences are below 2^63 and the sum of
/// squares below 2^127, exact. Input points (|c| <= 2^31 - 1) give values below 2^65.
detail::UInt128 squared_distance(const Point& p, const Point& q);

/// Sign of the dot product (b - a) . (c - a). Degree 2 in __int128, the bound of
/// orientation(Point...): exact for |c| < 2^61.
Sign dot_sign(const Point& a, const Point& b, const Point& c);

/// d / gcd(|d.x|, |d.y|) for d != 0: the primitive grid vector of d's direction, so that two
/// vectors have the same direction exactly when their primitive vectors are equal. Exact in
/// int64 for |c| < 2^63.
Point primitive_direction(const Point& d);

/// Twice the signed area of a ring (positive when counter-clockwise); 0 for fewer than three
/// vertices. Shoelace about the first vertex: in __int128 when every |c| < 2^31 (differences
/// below 2^32, each term below 2^65, n < 2^60 terms below 2^125), otherwise in GMP integers.
mpq_class twice_signed_area(std::span<const Point> ring);

/// The sign of twice_signed_area(ring), without building a GMP value when every |c| < 2^31.
Sign ring_orientation(std::span<const Point> ring);

// ---- Rational points -----------------------------------------------------------------------

/// |a - b|^2, exact. Degree 2: small points (|c| < 2^36) in __int128 (differences below 2^37,
/// the sum below 2^75), otherwise in GMP rationals.
mpq_class squared_distance(const RatPoint& a, const RatPoint& b);

/// a.x b.y - b.x a.y: twice the signed area of the triangle (0, a, b), the shoelace term of the
/// edge a -> b. Degree 2: small points in __int128 (below 2^73), otherwise GMP rationals.
mpq_class shoelace_term(const RatPoint& a, const RatPoint& b);

/// Twice the signed area of a ring, exact (the sum of cross(r0, r_i, r_i+1), GMP rationals).
mpq_class twice_signed_area(std::span<const RatPoint> ring);

/// Sign of the ring's signed area. Degree 2. Small points: the shoelace sum in __int128 (terms
/// below 2^73, so exact for fewer than 2^54 vertices). Otherwise a double filter: each term errs
/// by less than 2^-49 of its absolute products and the sum adds m 2^-53 of their total M, so
/// |sum| > (m + 8) 2^-49 M decides; else GMP (twice_signed_area).
Sign ring_orientation(std::span<const RatPoint> ring);

/// (a + b) / 2, exact (degree 1 over a constant); small when a + b is even and small.
RatPoint midpoint(const RatPoint& a, const RatPoint& b);

/// (a + b + c) / 3, exact (degree 1 over a constant), in GMP rationals.
RatPoint centroid(const RatPoint& a, const RatPoint& b, const RatPoint& c);

/// (b - a) turned counter-clockwise by 90 degrees: (-(b.y - a.y), b.x - a.x). Exact; small
/// integer points stay small integers.
RatPoint perpendicular(const RatPoint& a, const RatPoint& b);

// ---- Root sums: exact sums of square roots --------------------------------------------------
//
// Lengths of segments between grid points are square roots of integers, and the length-optimal
// decompositions (paper Appendix A.1-A.3) compare sums of them. Their sign is decided exactly: a
// certified double filter, then the canonical form over square-free radicands (square roots of
// distinct square-free integers are linearly independent over Q, so the canonical form is zero
// only when every coefficient is), then a fixed-point evaluation with floor square roots at
// 128, 256, ... bits until its error bound proves the sign.

/// sqrt(a) = s * sqrt(f) with f square-free (f = 0 for a = 0). Exact for every a < 2^66: trial
/// division by the primes p with p^3 <= (what is left of a), so that the cofactor left has at
/// most two prime factors (1, q, q^2 or q q'). Results are cached per radicand (per thread).
struct SquareFreeForm {
  detail::UInt128 f = 0;
  std::uint64_t s = 0;
};
SquareFreeForm square_free_form(detail::UInt128 a);

/// floor(sqrt(a)) for a < 2^126.
std::uint64_t integer_sqrt(detail::UInt128 a);
/// sqrt(a) when a (< 2^126) is a perfect square.
std::optional<std::uint64_t> exact_integer_sqrt(detail::UInt128 a);

/// sum_i c_i sqrt(a_i) with integer coefficients (|c| < 2^80) and radicands a_i < 2^66. Terms are
/// kept as given; sign() and compare() bring them to the canonical form sum_f C_f sqrt(f) over
/// distinct square-free f.
class RootSum {
 public:
  struct Term {
    detail::Int128 coef = 0;
    detail::UInt128 radicand = 0;
  };

  RootSum() = default;
  /// sqrt(a): the length of one segment with squared length a.
  static RootSum sqrt_of(detail::UInt128 a);
  /// |p - q| for grid points with |c| <= 2^31 - 1 (squared lengths below 2^65).
  static RootSum length(const Point& p, const Point& q);

  void add(detail::Int128 coef, detail::UInt128 radicand);
  RootSum& operator+=(const RootSum& other);
  RootSum& operator-=(const RootSum& other);
  RootSum& operator*=(detail::Int128 k);
  friend RootSum operator+(RootSum a, const RootSum& b) { return a += b; }
  friend RootSum operator-(RootSum a, const RootSum& b) { return a -= b; }
  friend RootSum operator*(detail::Int128 k, RootSum a) { return a *= k; }

  const std::vector<Term>& terms() const { return terms_; }
  bool empty() const { return terms_.empty(); }
  /// A double approximation (display and filters only).
  double approx() const;
  /// Exact sign of the sum (a predicate: counted). Filter: (k + 8) 2^-52 times the sum of the
  /// terms' magnitudes for k terms; then the canonical form and the fixed-point evaluation.
  Sign sign() const;
  /// "3*sqrt(2) + 1*sqrt(5)" in canonical form (for test messages).
  std::string to_string() const;

  friend Sign compare(const RootSum& a, const RootSum& b);
  friend bool operator==(const RootSum& a, const RootSum& b) { return compare(a, b) == Sign::Zero; }

 private:
  std::vector<Term> terms_;
};

/// Exact sign of a - b.
Sign compare(const RootSum& a, const RootSum& b);

/// Canonical form: (C_f, f) for distinct square-free f in increasing order, no zero C_f.
std::vector<RootSum::Term> canonical_terms(const std::vector<RootSum::Term>& terms);

/// A term q sqrt(a) with rational q and any non-negative integer a (lengths of segments between
/// rational points: sqrt(n / d) = sqrt(n d) / d).
struct RationalRootTerm {
  mpq_class coef;
  mpz_class radicand;
};

/// Exact sign of sum q_i sqrt(a_i) (a predicate: counted). Filter as RootSum::sign, skipped when a
/// radicand is beyond the double range. Radicands in one square class (a_i a_j a perfect square)
/// are merged pairwise with mpz_perfect_square_p (no factoring), then the sum is evaluated in
/// fixed point with floor square roots at 128, 256, ... bits until the bound proves the sign.
Sign sign_of_root_sum(const std::vector<RationalRootTerm>& terms);
/// The terms of a RootSum as RationalRootTerms.
std::vector<RationalRootTerm> to_rational_terms(const RootSum& sum);
/// |a - b| for rational points as one term.
RationalRootTerm length_term(const RatPoint& a, const RatPoint& b);
/// q sqrt(v) for a rational v >= 0 as one term: sqrt(n / d) = sqrt(n d) / d.
RationalRootTerm root_term(const mpq_class& v, const mpq_class& q = 1);

/// Sign of (sqrt(p) + sqrt(q)) - (sqrt(r) + sqrt(s)) for rationals p, q, r, s >= 0 (squared
/// lengths), exact. Filter: mpq get_d is within 2^-52 relative, sqrt adds 2^-53, and three
/// additions add at most 3 * 2^-53 * M with M the sum of the four roots: the double result is
/// within 2^-50 M of the exact one, and the filter trusts it beyond 2^-45 M, when every value is
/// zero or in (10^-280, 10^280). Exact fallback: sign_of_root_sum on the four terms.
Sign compare_root_sums(const mpq_class& p, const mpq_class& q, const mpq_class& r, const mpq_class& s);

}  // namespace msum
