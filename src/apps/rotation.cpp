// SPDX-License-Identifier: Apache-2.0
// Exact rotations: quarter turns, and rational ones from Pythagorean triples within a tolerance.
//
// A rotation by theta with rational cos and sin is (1 - t^2, 2 t) / (1 + t^2) for t = tan(theta / 2)
// rational. Any angle is a quarter turn plus a residue r in [-45, 45] degrees; t runs through the
// continued fraction convergents of tan(r / 2) until 2 atan(t) is within the tolerance of r.
#include <cmath>

#include "msum/nesting.hpp"

namespace msum {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Rotates (x, y) by quarter_turns * 90 degrees exactly.
void quarter_turns(int k, mpq_class& c, mpq_class& s) {
  switch (((k % 4) + 4) % 4) {
    case 0: c = 1, s = 0; break;
    case 1: c = 0, s = 1; break;
    case 2: c = -1, s = 0; break;
    default: c = 0, s = -1; break;
  }
}

}  // namespace

Rotation rational_rotation(const mpq_class& degrees, double tolerance_degrees) {
  Rotation out;
  out.degrees = degrees;
  // The nearest multiple of 90: k = floor(degrees / 90 + 1/2), exactly.
  const mpq_class quarters = degrees / 90 + mpq_class(1, 2);
  mpz_class k;
  mpz_fdiv_q(k.get_mpz_t(), quarters.get_num_mpz_t(), quarters.get_den_mpz_t());
  const mpq_class residue = degrees - mpq_class(k) * 90;  // in [-45, 45)
  const mpz_class k4 = k % 4;
  quarter_turns(static_cast<int>(k4.get_si()), out.cos, out.sin);
  if (sgn(residue) == 0) return out;

  out.exact = false;
  const double r = residue.get_d() * kPi / 180;
  const double target = std::tan(r / 2);
  // Convergents p/q of target's continued fraction.
  mpz_class p0 = 1, q0 = 0, p1, q1 = 1;
  double x = target;
  double a = std::floor(x);
  p1 = mpz_class(a);
  mpq_class t(p1, q1);
  for (int i = 0; i < 60; ++i) {
    const double angle = 2 * std::atan(t.get_d()) * 180 / kPi;
    out.error_degrees = std::fabs(angle - residue.get_d());
    if (out.error_degrees <= tolerance_degrees) break;
    const double frac = x - a;
    if (frac == 0) break;
    x = 1 / frac;
    a = std::floor(x);
    const mpz_class p2 = mpz_class(a) * p1 + p0, q2 = mpz_class(a) * q1 + q0;
    p0 = p1, q0 = q1, p1 = p2, q1 = q2;
    t = mpq_class(p1, q1);
    t.canonicalize();
  }
  const mpq_class c = (1 - t * t) / (1 + t * t), s = 2 * t / (1 + t * t);
  // Compose with the quarter turn.
  const mpq_class qc = out.cos, qs = out.sin;
  out.cos = qc * c - qs * s;
  out.sin = qs * c + qc * s;
  return out;
}

RatRing rotated(const RatRing& ring, const Rotation& rotation) {
  RatRing out;
  out.reserve(ring.size());
  for (const RatPoint& v : ring) {
    const mpq_class x = v.x(), y = v.y();
    out.emplace_back(rotation.cos * x - rotation.sin * y, rotation.sin * x + rotation.cos * y);
  }
  return out;
}

}  // namespace msum
