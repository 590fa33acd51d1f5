// SPDX-License-Identifier: Apache-2.0
// Explicit faces of a polygon cut by chords, shared by the Section 5.3 methods (KD, AB variants).
//
// The slab and AB methods place all chords first and trace the faces once (subdivision.cpp).
// KD and the AB variants decide each chord by looking at the sub-polygon it is drawn in (its
// vertex counts, its reflex corners, what is visible inside it), so they keep the faces of the
// current subdivision explicitly: a Face is a list of cycles, and a chord cuts one face in O(m)
// by splicing its cycles. See steiner_faces.cpp for the invariants.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "decompose/decompose_internal.hpp"
#include "msum/kernel_metrics.hpp"

namespace msum::decompose_detail {

/// The corner of a face at one position of one of its cycles: the open sector counter-clockwise
/// from apex->out to apex->in (as Corner, with exact rational points).
struct FaceCorner {
  RatPoint apex;
  RatPoint out;
  RatPoint in;
};

/// Interior angle above 180 degrees (one orientation).
bool is_reflex(const FaceCorner& corner);
/// The direction apex->toward lies strictly inside the corner (three orientations).
bool points_into(const FaceCorner& corner, const RatPoint& toward);
/// A chord toward `toward` (which points into the corner) leaves two angles of at most 180.
bool splits_convex(const FaceCorner& corner, const RatPoint& toward);
/// The chords from the apex to `ends` (those pointing into the corner) cut the corner into
/// angles of at most 180 degrees. Sorting by angle, then one orientation per gap.
bool eliminated_by(const FaceCorner& corner, const std::vector<RatPoint>& ends);

struct FacePosition {
  std::size_t cycle = 0;
  std::size_t index = 0;
  friend bool operator==(const FacePosition&, const FacePosition&) = default;
};

/// A face of the subdivision of the region by chords: cycles[0] is its outer cycle
/// (counter-clockwise), the others its holes (clockwise); the face lies on the left of every
/// cycle edge. The corner at each position (from the next position counter-clockwise to the
/// previous one) is exactly the face near that point, also where a cycle passes a point twice
/// (as after face tracing). Distinct cycles of a face share no point. Cycles may hold straight
/// vertices.
struct Face {
  std::vector<RatRing> cycles;

  FaceCorner corner(const FacePosition& at) const;
  const RatPoint& point(const FacePosition& at) const { return cycles[at.cycle][at.index]; }
  /// Every cycle edge, directed with the face on its left.
  std::vector<Segment> edges() const;
  std::size_t size() const;  ///< positions over all cycles
  std::vector<FacePosition> reflex_positions() const;
  /// No hole and no reflex corner: a convex piece (its outer cycle).
  bool is_convex() const;
};

/// The faces of the region (make_boundary) before any chord.
std::vector<Face> initial_faces(const Boundary& boundary);

/// The faces into which `chords` cut `face`, one chord after the other. Each chord runs inside
/// the face between two points of its boundary (or of an earlier chord in the list) and crosses
/// nothing. O(m) per chord (and point location of the holes when a cycle is cut in two).
std::vector<Face> split_face(const Face& face, const std::vector<Segment>& chords);

/// True when the open segment (v, w) meets no boundary point of the face, for v a face vertex
/// and w a face vertex or a point on a face edge, the direction v->w pointing strictly into a
/// corner of the face at v. Then the segment is a chord of the face. O(face size).
bool clear_segment(const Face& face, const RatPoint& v, const RatPoint& w);

/// The reflex region corners of the input (region_corners), in AB order: outer ring first, then
/// the holes, each in ring order. Index k is the corner's rank in that order.
class InputCorners {
 public:
  explicit InputCorners(const Boundary& boundary);

  std::size_t size() const { return entries_.size(); }
  const Corner& corner(std::size_t k) const { return entries_[k].corner; }
  /// The AB direction's integer point apex + (apex - in) + (apex - out) (footnote 5).
  const RatPoint& ab_toward(std::size_t k) const { return entries_[k].toward; }
  /// Both ring neighbours of the corner's apex are non-reflex region corners (AB+KD).
  bool neighbours_convex(std::size_t k) const { return entries_[k].neighbours_convex; }
  /// The input corner whose remaining reflex part is this reflex face corner. Every reflex face
  /// corner is such a part: chords end on straight edges or split existing corners.
  std::size_t index_of(const FaceCorner& reflex_face_corner) const;

 private:
  struct Entry {
    Corner corner;
    RatPoint toward;
    bool neighbours_convex;
  };
  std::vector<Entry> entries_;
  std::vector<std::pair<Point, std::size_t>> by_apex_;  // sorted by apex
};

/// One chord of an AB run: shot from input corner k.
struct AbShot {
  std::size_t k;
  Segment chord;  ///< from the corner's apex to the first point hit
};
using AbRun = std::vector<AbShot>;

/// The face's reflex positions with their input corner indices, in input (AB) order.
std::vector<std::pair<FacePosition, std::size_t>> reflex_in_order(const Face& face, const InputCorners& corners);

/// The angle-bisector rule inside one face, with `placed` chords already in it: the corners of
/// `order` (reflex positions of the face, in input order), each unless the chords ending at it
/// split it into convex angles, shooting along its input corner's AB direction to the first
/// point of the face boundary, of `placed` or of an earlier chord of the run. `before`, if
/// given, is the run on the same face without `placed`: its hits are reused wherever the
/// segment they lie on is still there (then only the chords that differ need testing), which
/// makes a run after one more chord cost about the chords it changes instead of O(m) each.
AbRun ab_run(const Face& face, const InputCorners& corners,
             const std::vector<std::pair<FacePosition, std::size_t>>& order, const std::vector<Segment>& placed,
             const AbRun* before);

/// The chords of ab_run (nothing placed) from the reflex corners whose input index passes `take`
/// (all when empty).
std::vector<Segment> ab_chords(const Face& face, const InputCorners& corners,
                               const std::function<bool(std::size_t)>& take = {});

/// The current subdivision for the AB variants: the live faces, where each reflex input corner
/// still has its reflex part, the chords added so far, and per face the AB run it would get.
class FaceSet {
 public:
  FaceSet(const InputCorners& corners, std::vector<Face> faces);

  struct Where {
    std::size_t face;
    FacePosition at;
  };
  /// The face and position of input corner k's reflex part, if it is not eliminated yet.
  std::optional<Where> where(std::size_t k) const { return where_[k]; }
  const Face& face(std::size_t id) const { return *faces_[id]; }
  bool alive(std::size_t id) const { return faces_[id].has_value(); }
  /// Reflex positions of a live face with their input corner indices, in input order.
  const std::vector<std::pair<FacePosition, std::size_t>>& reflex(std::size_t id) const { return reflex_[id]; }
  std::size_t chords() const { return chords_; }

  /// Cuts face `id` by the chords (non-crossing, inside the face).
  void split(std::size_t id, const std::vector<Segment>& chords);
  /// Adds the AB chord of input corner k, which must be the first reflex corner left in its
  /// face in input order (so the face's AB run, if known, goes on unchanged in the parts).
  void add_ab_chord(std::size_t k);
  /// Cuts face `id` by the chords only if that does not increase |chords| + (chords AB would
  /// still add): chords.size() + |AB run after| <= |AB run before|. Returns whether it did.
  bool split_if_no_worse(std::size_t id, const std::vector<Segment>& chords);
  /// The AB run of face `id` (cached per face).
  const AbRun& ab_run_of(std::size_t id);

  /// AB chords in every face that still has a reflex corner, then the pieces.
  MethodOutput finish_with_ab();

 private:
  std::size_t add(Face face);
  void remove(std::size_t id);
  std::vector<std::size_t> replace(std::size_t id, const std::vector<Segment>& chords);
  /// Hands each shot of a run on the union of the new faces `ids` to the face holding its corner.
  void give_runs(const AbRun& run, const std::vector<std::size_t>& ids);

  const InputCorners& corners_;
  std::vector<std::optional<Face>> faces_;
  std::vector<std::vector<std::pair<FacePosition, std::size_t>>> reflex_;
  std::vector<std::optional<AbRun>> runs_;
  std::vector<std::optional<Where>> where_;
  std::size_t chords_ = 0;
};

}  // namespace msum::decompose_detail
