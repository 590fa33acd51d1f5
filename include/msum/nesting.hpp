// SPDX-License-Identifier: Apache-2.0
// No-fit and inner-fit polygons for nesting (strip packing): every ordered pair of oriented items
// summed exactly, in parallel, with their perfect fits (part of the apps module).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "msum/budget.hpp"
#include "msum/sum.hpp"

namespace msum {

/// An item to place: its shape (a simple polygon; its first vertex is its reference point), how
/// many copies, and the rotations it may take, in degrees.
struct NestingItem {
  std::string id;  ///< as written in the instance ("0", "i_3")
  long demand = 1;
  std::vector<mpq_class> orientations;  ///< exact from the text, e.g. 0 and 180
  RatRing shape;                        ///< validated, counter-clockwise, vertex 0 as given
};

/// A strip-packing instance: items placed in the strip [0, length] x [0, strip_height].
struct NestingInstance {
  std::string name;
  std::vector<NestingItem> items;
  std::optional<mpq_class> strip_height;
};

/// A rotation by `degrees` with rational cos and sin (cos^2 + sin^2 = 1 exactly). Multiples of 90
/// degrees are exact; other angles are the nearest quarter turn composed with a rotation by
/// 2 atan(t) for a rational t (a Pythagorean triple) within `error_degrees` of the residue.
struct Rotation {
  mpq_class degrees;
  mpq_class cos, sin;
  bool exact = true;
  double error_degrees = 0;  ///< |angle of (cos, sin) - degrees|, a double estimate; 0 when exact
};
/// The rotation for `degrees` whose angle is within `tolerance_degrees` (> 0) of it: a continued
/// fraction convergent of tan(residue / 2), the first one that is close enough.
Rotation rational_rotation(const mpq_class& degrees, double tolerance_degrees);
/// The smallest tolerance the CLI and the API accept: the convergents are computed in doubles, so
/// an angle cannot be met much closer than about 1e-14 degrees.
inline constexpr double kMinRotationTolerance = 1e-12;
/// The ring rotated about the origin, exactly.
RatRing rotated(const RatRing& ring, const Rotation& rotation);

struct NfpOptions {
  unsigned threads = 0;             ///< worker threads; 0: std::thread::hardware_concurrency()
  double tolerance_degrees = 1e-6;  ///< for rotations that are not multiples of 90 degrees
  /// The strip's length for the inner-fit polygons; unset: the sum over items of demand times the
  /// widest orientation's width, which no packing needs to exceed.
  std::optional<mpq_class> strip_length;
  SumOptions sum;  ///< for each sum (its budget is ignored: see `limits`)
  /// Limits for every worker: each runs under its own Budget with them (a limit reached stops
  /// the batch and is thrown from no_fit_polygons as LimitExceeded). Null: none.
  const Limits* limits = nullptr;
  /// Called on the calling thread with (sums done, sums to do): once when the workers have
  /// started, then about every 200 ms. It may throw: the workers stop and the exception is rethrown.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// An item in one of its orientations: shape rotated about the origin (the reference point is
/// shape[0], the rotated first vertex).
struct OrientedItem {
  std::size_t item = 0, orientation = 0;
  Rotation rotation;
  RatRing shape;
};

/// The no-fit polygon of B around A: NFP = A + -(B - b0), b0 = B's reference point. B placed with
/// its reference point at t overlaps A's interior exactly when t is inside NFP and off `tight`;
/// the tight set is B's perfect fits against A (placements touching A on both sides).
struct NoFitPolygon {
  std::size_t a = 0, b = 0;  ///< indices into NfpSet::oriented
  RatPolygonSet polygons;
  TightSet tight;
};

/// The translations t of B's reference point with B inside the strip: a rectangle, or a segment
/// or a point where B fits the strip's height or length exactly (as `tight`; with the default
/// length a lone item of demand 1 fits it exactly), or empty.
struct InnerFit {
  std::size_t oriented = 0;
  RatPolygonSet polygons;
  TightSet tight;
};

struct NfpSet {
  std::vector<OrientedItem> oriented;  ///< items in order, each in its orientations in order
  std::vector<NoFitPolygon> nfps;      ///< every ordered pair (a, b), a-major
  std::vector<InnerFit> ifps;          ///< one per oriented item; empty without a strip height
  mpq_class strip_length;
  std::size_t sums = 0;        ///< Minkowski sums computed
  std::size_t from_cache = 0;  ///< NFPs taken from an equal pair of shapes, or mirrored from (b, a)
};

/// Every NFP and inner-fit polygon of the instance. Pairs of equal shapes are summed once (a cache
/// keyed by both oriented shapes), and NFP(b, a) = -NFP(a, b) + a0 + b0 is derived, not summed.
/// The result does not depend on the number of threads. Errors: those of minkowski_sum.
Result<NfpSet> no_fit_polygons(const NestingInstance& instance, const NfpOptions& options = {});

}  // namespace msum
