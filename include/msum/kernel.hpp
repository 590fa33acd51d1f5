// SPDX-License-Identifier: Apache-2.0
// Exact geometric kernel: grid points, rational points and filtered exact predicates.
//
// Input coordinates are integers with |c| <= kMaxAbsCoord = 2^31 - 1 (checked when a polygon is
// built). Points constructed by the algorithms (Steiner points, intersections, sums of rational
// points) are exact rationals (RatPoint). Every predicate is decided exactly: a floating-point
// filter answers only when its error bound proves the sign, otherwise the exact GMP evaluation
// runs. No epsilon anywhere.
#pragma once

#include <gmpxx.h>

#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace msum {

using Coord = std::int64_t;

/// Largest admissible |coordinate| of an input vertex: 2^31 - 1. With it, sums of two input
/// points (|c| < 2^32) and differences of such sums (|d| < 2^33) keep every integer predicate
/// below inside __int128 (see each predicate's bound).
inline constexpr int kCoordBits = 31;
inline constexpr Coord kMaxAbsCoord = (Coord{1} << kCoordBits) - 1;

inline constexpr bool in_exact_range(Coord c) { return c >= -kMaxAbsCoord && c <= kMaxAbsCoord; }

enum class Sign : std::int8_t { Negative = -1, Zero = 0, Positive = 1 };

/// "negative", "zero", "positive".
std::string_view to_string(Sign s);
std::optional<Sign> parse_sign(std::string_view name);

inline Sign operator-(Sign s) { return static_cast<Sign>(-static_cast<int>(s)); }
template <class T>
inline Sign sign_of(const T& v) {
  return v > 0 ? Sign::Positive : (v < 0 ? Sign::Negative : Sign::Zero);
}
inline Sign sign_of(const mpq_class& v) { return static_cast<Sign>(sgn(v)); }
inline Sign sign_of(const mpz_class& v) { return static_cast<Sign>(sgn(v)); }

/// A grid point. Lexicographic order (x, then y).
struct Point {
  Coord x = 0;
  Coord y = 0;
  friend auto operator<=>(const Point&, const Point&) = default;
};

inline Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
inline Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }

namespace detail {
/// Integer coordinates below 2^kSmallBits in magnitude take the __int128 fast paths: an
/// orientation then needs < 2^(2*37+1) and an intersection numerator < 2^114.
inline constexpr int kSmallBits = 36;
__extension__ typedef __int128 Int128;
/// The exact value of a 128-bit integer as a GMP integer.
mpz_class to_mpz(Int128 v);
class ExactCoords;  // src/kernel/exact_coords.hpp: the kernel's view of a point's exact value
}  // namespace detail

/// An exact rational point, with double approximations for the filters.
///
/// Two representations behind one value type, chosen at construction: small integers
/// (|c| < 2^kSmallBits, held inline, no allocation) and GMP rationals in lowest terms. The
/// crossings of two segments with small integer ends are computed in __int128 (homogeneous
/// triples) and reduced to rationals at once.
///
/// Immutable: nothing changes after construction (no lazy caches), so points may be read from
/// several threads at once. The rationals are shared by copies, read-only, through an atomic
/// reference count, so a copy costs one increment. A point is 40 bytes: the two doubles, and
/// either the two small integers or the address of the shared rationals (one allocation holding
/// every limb). x() and y() return the exact value by value (a fresh mpq); the kernel's exact
/// fallbacks read the representation in place (src/kernel/exact_coords.hpp) without allocating.
/// Invariant: |fx - x| <= 2^-51 |x| and likewise for y, unless !filterable() (a coordinate whose
/// magnitude is below the normal double range); fx, fy are exact for small points.
class RatPoint {
 public:
  RatPoint() = default;
  RatPoint(const Point& p);  // NOLINT(google-explicit-constructor): every grid point is a RatPoint
  RatPoint(mpq_class x, mpq_class y);
  /// Marks rationals already in lowest terms (results of GMP arithmetic): skips canonicalize.
  struct Canonical {};
  RatPoint(mpq_class x, mpq_class y, Canonical);
  /// The point (x / w, y / w), w != 0; |x|, |y|, |w| < 2^126.
  static RatPoint homogeneous(detail::Int128 x, detail::Int128 y, detail::Int128 w);

  RatPoint(const RatPoint& o) noexcept
      : fx_(o.fx_), fy_(o.fy_), iy_(o.iy_), small_(o.small_), filterable_(o.filterable_) {
    if (small_) {
      ix_ = o.ix_;
    } else {
      rep_ = o.rep_;
      retain(rep_);
    }
  }
  RatPoint(RatPoint&& o) noexcept : fx_(o.fx_), fy_(o.fy_), iy_(o.iy_), small_(o.small_), filterable_(o.filterable_) {
    take(o);
  }
  RatPoint& operator=(const RatPoint& o) noexcept {
    if (!o.small_) retain(o.rep_);
    if (!small_) release(rep_);
    copy_fields(o);
    if (small_) {
      ix_ = o.ix_;
    } else {
      rep_ = o.rep_;
    }
    return *this;
  }
  RatPoint& operator=(RatPoint&& o) noexcept {
    if (this == &o) return *this;
    if (!small_) release(rep_);
    copy_fields(o);
    take(o);
    return *this;
  }
  ~RatPoint() {
    if (!small_) release(rep_);
  }

  /// Exact coordinates in lowest terms.
  mpq_class x() const;
  mpq_class y() const;
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  bool is_integer() const;
  /// Integer coordinates with |c| < 2^detail::kSmallBits: then ix(), iy() hold them.
  bool is_small() const { return small_; }
  /// False when a coordinate is non-zero but below 2^-1022 in magnitude: the filters then defer
  /// to the exact evaluation (the relative error bound of the doubles does not hold there).
  bool filterable() const { return filterable_; }
  /// The coordinates of a small point (only then).
  std::int64_t ix() const { return ix_; }
  std::int64_t iy() const { return iy_; }
  /// The grid point, if is_integer() and in int64 range; otherwise throws InternalError.
  Point to_point() const;
  /// "x y" with exact p/q coordinates, e.g. "7/2 -3".
  std::string to_string() const;

  friend bool operator==(const RatPoint& a, const RatPoint& b);

 private:
  friend class detail::ExactCoords;
  struct Rational;  // the coordinates of a point that is not small (src/kernel/exact_coords.hpp)
  static void retain(const Rational* r) noexcept;
  static void release(const Rational* r) noexcept;
  void copy_fields(const RatPoint& o) noexcept {
    fx_ = o.fx_;
    fy_ = o.fy_;
    iy_ = o.iy_;
    small_ = o.small_;
    filterable_ = o.filterable_;
  }
  // After the other fields are copied from o: takes o's coordinate or its reference.
  void take(RatPoint& o) noexcept {
    if (small_) {
      ix_ = o.ix_;
    } else {
      rep_ = o.rep_;
      o.small_ = true;
      o.ix_ = 0;
    }
  }

  double fx_ = 0, fy_ = 0;
  union {
    std::int64_t ix_ = 0;  ///< x of a small point
    const Rational* rep_;  ///< the shared rationals (one reference held) of a point that is not small
  };
  std::int64_t iy_ = 0;  ///< y of a small point
  bool small_ = true;
  bool filterable_ = true;
};

RatPoint operator+(const RatPoint& a, const RatPoint& b);
RatPoint operator-(const RatPoint& a, const RatPoint& b);

// ---- Predicates on grid points -------------------------------------------------------------

/// Sign of the cross product (b - a) x (c - a): Positive when a, b, c turn left (counter-clockwise).
/// Degree 2 in __int128: for |c| < 2^b, differences < 2^(b+1) and the result < 2^(2b+3), exact
/// for b <= 61. Inputs here are input points (b = 31), their sums (b = 32) and the integer points
/// of the decompositions (apex + direction, below 5 * 2^31).
Sign orientation(const Point& a, const Point& b, const Point& c);

// ---- Predicates on rational points (filtered, exact fallback) ------------------------------

/// As above for rational points. Filter: double evaluation with a forward error bound of
/// 2^-49 * M where M is the sum of the absolute products; exact fallback in GMP rationals.
Sign orientation(const RatPoint& a, const RatPoint& b, const RatPoint& c);

namespace detail {
Sign compare_x_filtered(const RatPoint& a, const RatPoint& b);
Sign compare_y_filtered(const RatPoint& a, const RatPoint& b);
}  // namespace detail

/// Sign(a.x - b.x), Sign(a.y - b.y), and lexicographic (x, then y). Degree 1: exact on small
/// integers, else a double filter with bound 2^-50 (|fa| + |fb|), else GMP.
inline Sign compare_x(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return sign_of(a.ix() - b.ix());
  return detail::compare_x_filtered(a, b);
}
inline Sign compare_y(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) return sign_of(a.iy() - b.iy());
  return detail::compare_y_filtered(a, b);
}
inline Sign compare_xy(const RatPoint& a, const RatPoint& b) {
  if (a.is_small() && b.is_small()) {
    return a.ix() != b.ix() ? sign_of(a.ix() - b.ix()) : sign_of(a.iy() - b.iy());
  }
  Sign s = compare_x(a, b);
  return s != Sign::Zero ? s : compare_y(a, b);
}

/// Strict weak order for sorting and maps: lexicographic.
struct RatPointLess {
  bool operator()(const RatPoint& a, const RatPoint& b) const { return compare_xy(a, b) == Sign::Negative; }
};

/// Sign of the dot product (b - a) . (c - a). Degree 2.
Sign dot_sign(const RatPoint& a, const RatPoint& b, const RatPoint& c);

/// Compares the directions of the vectors u = a - o and v = b - o by their angle measured
/// counter-clockwise from the positive x axis, in [0, 2 pi). Negative when angle(u) < angle(v).
/// Both vectors must be non-zero. Degree 2 (a half-plane test, then an orientation).
Sign compare_angle(const RatPoint& o, const RatPoint& a, const RatPoint& b);

/// Sign of the cross product (a1 - a0) x (b1 - b0) of two vectors given by their ends, without
/// constructing them. Degree 2; same filter as orientation.
Sign cross_sign(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1);

/// compare_angle for the vectors a1 - a0 and b1 - b0 (both non-zero), without constructing them.
Sign compare_direction(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1);

/// True when p lies on the closed segment [a, b] (a != b).
bool on_segment(const RatPoint& p, const RatPoint& a, const RatPoint& b);

/// True when p lies strictly between a and b on segment [a, b] (not at an endpoint).
bool in_segment_interior(const RatPoint& p, const RatPoint& a, const RatPoint& b);

/// How two closed segments [a, b] and [c, d] (each of positive length) meet.
enum class SegmentMeet {
  Disjoint,
  Point,    ///< exactly one common point (a crossing, a T-junction or a shared endpoint)
  Overlap,  ///< collinear with a common part of positive length
};

/// "disjoint", "point", "overlap".
std::string_view to_string(SegmentMeet meet);
std::optional<SegmentMeet> parse_segment_meet(std::string_view name);

struct SegmentIntersection {
  SegmentMeet kind = SegmentMeet::Disjoint;
  RatPoint first;   ///< the common point, or the lexicographically smaller end of the overlap
  RatPoint second;  ///< the larger end of the overlap (Overlap only)
};

/// Exact intersection of two closed segments. The common point is built exactly (degree 3 over
/// degree 2 in the coordinates).
SegmentIntersection intersect_segments(const RatPoint& a, const RatPoint& b, const RatPoint& c,
                                       const RatPoint& d);

/// Cheap exact test: do closed segments [a, b] and [c, d] share a point?
bool segments_intersect(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d);

/// The intersection point of the lines a + s (b - a) and c + t (d - c); the lines must not be
/// parallel (checked: throws InternalError).
RatPoint line_intersection(const RatPoint& a, const RatPoint& b, const RatPoint& c, const RatPoint& d);

/// Twice the signed area of the triangle a, b, c (exact).
mpq_class cross(const RatPoint& a, const RatPoint& b, const RatPoint& c);

/// Compares, at the height of p, the x coordinates of the lines through a0, a1 and through b0,
/// b1 (neither horizontal): Negative when the first is further west. Ray shooting in the planar
/// map. Degree 3 over degree 1; exact rationals (callers first separate by bounding boxes).
Sign compare_x_at_y(const RatPoint& a0, const RatPoint& a1, const RatPoint& b0, const RatPoint& b1, const RatPoint& p);

// ---- Instrumentation -----------------------------------------------------------------------

/// Counts of predicate evaluations and constructions: an explicit context owned by the caller.
///
/// No global state: a KernelCounters belongs to whoever wants counts, and a CounterScope installs
/// it as the active context of the current thread (a thread_local pointer; null: not counting)
/// for the scope's lifetime. Predicates count into the active context of the thread that runs
/// them, so two threads never share counters and each counts exactly its own work. Scopes nest:
/// when an inner scope ends, what it counted is also added to the context that was active before
/// it (unless that is the same object), so an outer caller still sees the work done inside, e.g.
/// minkowski_sum counts into its SumStats and, through the caller's scope, into the caller's
/// counters. Outside any scope nothing is counted; a counter costs one thread_local load and a
/// branch per predicate.
///
///     KernelCounters counters;
///     {
///       CounterScope scope(&counters);
///       ... orientation(a, b, c) ...
///     }
///     use(counters.exact);
struct KernelCounters {
  std::uint64_t filtered = 0;       ///< predicates decided by the floating-point filter or __int128
  std::uint64_t exact = 0;          ///< predicates that needed the exact fallback
  std::uint64_t constructions = 0;  ///< intersection points built
  KernelCounters& operator+=(const KernelCounters& o);
  friend KernelCounters operator-(KernelCounters a, const KernelCounters& b);
  friend bool operator==(const KernelCounters&, const KernelCounters&) = default;
};

/// Makes `counters` the current thread's active context until the end of the scope (null: count
/// nothing inside it), then restores the previous one and adds to it what this scope counted.
/// Scopes must end in reverse order of construction on the thread that made them (as automatic
/// variables do).
class CounterScope {
 public:
  explicit CounterScope(KernelCounters* counters);
  ~CounterScope();
  CounterScope(const CounterScope&) = delete;
  CounterScope& operator=(const CounterScope&) = delete;

 private:
  KernelCounters* counters_;
  KernelCounters* previous_;
  KernelCounters start_;  ///< *counters_ when the scope began
};

/// The current thread's active context (null when not counting).
KernelCounters* active_counters();

}  // namespace msum
