// SPDX-License-Identifier: Apache-2.0
// The kernel's read-only view of a RatPoint's exact value, for the exact fallbacks.
#pragma once

#include <memory>

#include "msum/kernel.hpp"

namespace msum {

/// The coordinates of a point that is not small, in lowest terms, in one allocation.
///
/// Compact (every numerator and denominator within two limbs, as every crossing of input-sized
/// segments is): q[axis] are read-only GMP views (mpz_roinit_n) over the limbs stored here, so a
/// crossing costs one allocation instead of five. Otherwise q[axis] are GMP's own rationals,
/// cleared with the point. Never copied or moved: the views point into the object.
struct RatPoint::Rational {
  static constexpr int kInlineLimbs = 2;  ///< per integer: magnitudes below 2^128

  __mpq_struct q[2];
  mp_limb_t limbs[2][2][kInlineLimbs];  ///< [axis][numerator, denominator]
  bool owned = false;

  /// x = xn / xd and y = yn / yd, already in lowest terms (xd, yd > 0).
  static std::shared_ptr<const Rational> compact(detail::Int128 xn, detail::Int128 xd, detail::Int128 yn,
                                                 detail::Int128 yd);
  /// x and y in lowest terms: compact when they fit, else GMP's own (moved from x and y).
  static std::shared_ptr<const Rational> of(mpq_class&& x, mpq_class&& y);

  Rational() = default;
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
  ~Rational() {
    if (owned) {
      mpq_clear(&q[0]);
      mpq_clear(&q[1]);
    }
  }
};

namespace detail {

static_assert(GMP_LIMB_BITS == 64 && GMP_NAIL_BITS == 0, "ExactCoords stores an int64 in one limb");

/// A point's coordinates as fractions num / den in lowest terms, den > 0: the GMP integers of a
/// rational point, or read-only GMP views (mpz_roinit_n) of the integers of a small point, over
/// den 1. No allocation: a small point needs no mpq of its own to take part in exact arithmetic. Views may point into this object: it is neither copied nor moved, and
/// lives on the stack of one predicate call.
class ExactCoords {
 public:
  explicit ExactCoords(const RatPoint& p);
  ExactCoords(const ExactCoords&) = delete;
  ExactCoords& operator=(const ExactCoords&) = delete;

  mpz_srcptr num(int axis) const { return num_[axis]; }
  mpz_srcptr den(int axis) const { return den_[axis]; }
  /// The canonical rational of the axis when the point holds one, else null.
  mpq_srcptr rational(int axis) const { return rational_[axis]; }
  /// The coordinate as a canonical GMP rational for mpq arithmetic: the point's own, or a
  /// read-only view of a small coordinate over 1 (shallow copies of the mpz views).
  mpq_srcptr q(int axis) const { return rational_[axis] ? rational_[axis] : &small_q_[axis]; }

 private:
  mpz_srcptr view(int slot, std::int64_t v);

  mp_limb_t limbs_[3];
  __mpz_struct views_[3];
  __mpq_struct small_q_[2];
  mpz_srcptr num_[2], den_[2];
  mpq_srcptr rational_[2] = {nullptr, nullptr};
};

}  // namespace detail
}  // namespace msum
