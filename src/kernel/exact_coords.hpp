// SPDX-License-Identifier: Apache-2.0
// The kernel's read-only view of a RatPoint's exact value, for the exact fallbacks.
#pragma once

#include <atomic>

#include "msum/kernel.hpp"

namespace msum {

/// The coordinates of a point that is not small, in lowest terms, in one allocation.
///
/// A header (reference count, the four integers' signed limb counts) followed by the limbs of
/// x's numerator, x's denominator, y's numerator and y's denominator, each exactly as long as it
/// needs: a crossing of input-sized segments takes one allocation of about 72 bytes, where GMP
/// integers took five. ExactCoords reads the integers through read-only GMP views
/// (mpz_roinit_n). Made by make(), freed by the last RatPoint that refers to it.
struct RatPoint::Rational {
  mutable std::atomic<std::uint32_t> refs{1};
  std::int32_t sizes[2][2] = {};  ///< [axis][numerator, denominator]: signed, as mpz_roinit_n takes them

  /// The limbs of the numerator (part 0) or the denominator (part 1) of the axis' coordinate.
  const mp_limb_t* limbs(int axis, int part) const;

  /// x = xn / xd and y = yn / yd, already in lowest terms (xd, yd > 0).
  static const Rational* make(detail::Int128 xn, detail::Int128 xd, detail::Int128 yn, detail::Int128 yd);
  /// x and y, in lowest terms.
  static const Rational* make(const mpq_class& x, const mpq_class& y);

 private:
  /// Where the limbs start after the header.
  static constexpr std::size_t kLimbOffset = (sizeof(std::atomic<std::uint32_t>) + sizeof(std::int32_t[2][2]) +
                                              alignof(mp_limb_t) - 1) / alignof(mp_limb_t) * alignof(mp_limb_t);
  /// A Rational with room for the limbs that `sizes` call for; the caller fills them.
  static Rational* allocate(const std::int32_t (&sizes)[2][2]);
  mp_limb_t* limbs(int axis, int part) { return const_cast<mp_limb_t*>(std::as_const(*this).limbs(axis, part)); }
};

namespace detail {

static_assert(GMP_LIMB_BITS == 64 && GMP_NAIL_BITS == 0, "ExactCoords stores an int64 in one limb");

/// A point's coordinates as fractions num / den in lowest terms, den > 0: the GMP integers of a
/// rational point, or read-only GMP views (mpz_roinit_n) of the integers of a small point, over
/// den 1, or of the inline integers of a compact rational point. No allocation: no point needs an
/// mpq of its own to take part in exact arithmetic. Views may point into this object: it is
/// neither copied nor moved, and lives on the stack of one predicate call.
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

  /// The point (xn / xd, yn / yd), fractions already in lowest terms, xd, yd > 0 (the kernel's
  /// fixed-width constructions; a small point when both are small integers).
  static RatPoint from_fractions(Int128 xn, Int128 xd, Int128 yn, Int128 yd);

 private:
  mpz_srcptr view(int slot, std::int64_t v);

  mp_limb_t limbs_[3];
  __mpz_struct views_[3];
  __mpq_struct small_q_[2];  // a small point's coordinates, or views of a compact point's
  mpz_srcptr num_[2], den_[2];
  mpq_srcptr rational_[2] = {nullptr, nullptr};
};

}  // namespace detail
}  // namespace msum
