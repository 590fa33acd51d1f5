// SPDX-License-Identifier: Apache-2.0
// AB with 2-reflex eliminators (paper Section 5.3): improved, reflex and small-side AB.
//
// A 2-reflex eliminator is a chord between the apexes of two reflex corners v and w of one face
// (steiner_faces.hpp) whose open segment meets no boundary point, and whose direction splits
// both corners into angles of at most 180 degrees (points_into and splits_convex at both ends,
// as greedy_convex.cpp's rank 2): one chord eliminates two reflex vertices. Corners that earlier
// chords eliminated have no reflex part left and are skipped. Candidates from v are tried
// nearest first (exact squared length, then input order of w).
//   improved-angle-bisector: the reflex input corners in AB order; each one still reflex takes
//     the nearest visible eliminator that passes check (3) below, else its AB chord
//     (angle_bisector.cpp's direction, to the first point of its face's boundary).
//   reflex-angle-bisector: passes over the reflex corners in AB order, each still reflex taking
//     an eliminator if it has one, until a pass takes none; then AB in every face. A pass can
//     only find what check (3) below refused in the pass before (chords never let two reflex
//     corners see each other anew, and corners change only where chords end), so another pass
//     runs only after a pass that took one and refused one.
//   small-side-angle-bisector: among all eliminators in all faces, take the one with the fewest
//     remaining reflex corners on its smaller side, then the shorter, then the first in input
//     order; repeat; then AB. An eliminator joining two cycles of its face does not split it:
//     both of its "sides" are the whole face, so it counts every other reflex corner of the face.
//     Eliminators found at the start stay valid until an end is eliminated or a taken chord
//     crosses them (no other chord enters a face in this phase), so they are found once.
//
// At most as many pieces as angle-bisector. Pieces = (a constant of the input) + chords: a chord
// between boundary points adds a face, or joins two boundary components; at the end every face
// is convex, so every component is joined, whatever the chords. Compare chords, then. For a
// subdivision S (the region cut by chords) let AB(S) be the chords the AB rule would still add
// (remaining reflex corners in AB order, each unless eliminated, along its input AB direction to
// the first boundary or chord point), c(S) = |AB(S)| and Phi(S) = |S| + c(S). Then:
//   (1) Phi(empty) is the chord count of angle-bisector (steiner_faces.cpp shows that the input
//       direction eliminates what remains of a corner); c(S) is the sum over the faces of S, the
//       AB chords of a face staying inside it (FaceSet::ab_run_of).
//   (2) If every reflex corner before k in AB order is eliminated in S and k is not, AB(S) starts
//       with k's AB chord a and continues as AB(S + a): Phi(S + a) = Phi(S). This covers the AB
//       chords of improved AB (each visited corner is eliminated by its own step) and the final
//       AB phase of the other two.
//   (3) An eliminator e is taken only if Phi(S + e) <= Phi(S), i.e. 1 + c(new faces) <= c(face)
//       (FaceSet::split_if_no_worse); otherwise the next candidate is tried (improved, reflex)
//       or e is dropped for good (small side).
//   (4) At the end no reflex corner is left, c = 0, so the chord count Phi(end) <= Phi(empty).
// The check in (3) is needed: AB chords sometimes end exactly at a reflex vertex and eliminate
// it as well, and an eliminator that blocks such chords can cost more than it saves. The test
// NeverMorePiecesThanAngleBisectorWhereThePapersRuleWouldLose (steiner_variants_test.cpp) has a
// 22-vertex square with V-notches where the eliminator (17, 3)-(3, 6) blocks the AB chord
// (17, 6)-(3, 6), which ends at the reflex (3, 6) and eliminates it: improved and reflex AB
// without the check give 6 pieces, AB 5; and a 28-vertex one where small side without it gives
// 8, AB 7. In generic inputs the check hardly ever refuses.
//
// Complexity, for a face of m positions and r_f reflex corners: the eliminators of one corner
// cost O(r_f) direction tests plus O(m) per visibility test (nearest first, until one passes);
// check (3) costs one AB run of the face from scratch (O(r_f m)) the first time, then reuses the
// run from before the chord, O(r_f) plus O(m) per AB chord that the eliminator changes (ab_run).
// Small side finds all eliminators once (O(r^2) direction tests; the visibility of all of them
// at once by walking the polygon's swept triangulation, visibility_table.cpp, or where rings
// touch O(n) per visibility test), then
// per step scans them, recounting sides in the faces just cut: O(1) each with prefix sums over
// the cycles, O(h) in a face with h holes after O(h m) to set up parity prefix sums.
// Predicates: orientation, segments_intersect, on_segment, compare_y (exact); shoot_ray.
#include <algorithm>
#include <cstdint>
#include <map>

#include "decompose/monotone.hpp"
#include "decompose/steiner_faces.hpp"

namespace msum::decompose_detail {

namespace {

struct Eliminator {
  std::size_t kv, kw;  // input corner indices
  RatPoint v, w;
  mpq_class length2;
};

bool eliminates_both(const FaceCorner& cv, const FaceCorner& cw) {
  return points_into(cv, cw.apex) && splits_convex(cv, cw.apex) && points_into(cw, cv.apex) &&
         splits_convex(cw, cv.apex);
}

bool nearer(const Eliminator& a, const Eliminator& b) {
  const int c = cmp(a.length2, b.length2);
  return c != 0 ? c < 0 : a.kw < b.kw;
}

// Eliminator candidates from input corner kv's reflex part in its face, nearest first; their
// visibility is not tested yet.
std::vector<Eliminator> eliminators_from(const FaceSet& faces, std::size_t kv) {
  const FaceSet::Where at = *faces.where(kv);
  const Face& face = faces.face(at.face);
  const FaceCorner cv = face.corner(at.at);
  std::vector<Eliminator> out;
  for (const auto& [position, kw] : faces.reflex(at.face)) {
    if (kw == kv) continue;
    const FaceCorner cw = face.corner(position);
    if (cw.apex == cv.apex || !eliminates_both(cv, cw)) continue;
    out.push_back({kv, kw, cv.apex, cw.apex, squared_distance(cv.apex, cw.apex)});
  }
  std::sort(out.begin(), out.end(), nearer);
  return out;
}

enum class Outcome { Taken, NoneVisible, Refused };

// Takes the nearest visible eliminator from corner k that passes check (3). Refused: there were
// visible ones, and check (3) turned them all down.
Outcome take_eliminator(FaceSet& faces, std::size_t k) {
  const std::size_t id = faces.where(k)->face;
  bool refused = false;
  for (const Eliminator& e : eliminators_from(faces, k)) {
    if (!clear_segment(faces.face(id), e.v, e.w)) continue;
    if (faces.split_if_no_worse(id, {{e.v, e.w}})) return Outcome::Taken;
    refused = true;
  }
  return refused ? Outcome::Refused : Outcome::NoneVisible;
}

// ---- Small side ----------------------------------------------------------------------------------

class SmallSide {
 public:
  // `visible`: the reflex vertex pairs that see each other in the polygon (visibility_table.cpp),
  // which is clear_segment on the initial faces; without it (touching rings) clear_segment.
  SmallSide(FaceSet& faces, std::size_t corner_count, const std::optional<std::vector<std::pair<Point, Point>>>& visible)
      : faces_(faces) {
    for (std::size_t k = 0; k < corner_count; ++k) {
      if (!faces_.where(k)) continue;
      for (const Eliminator& e : eliminators_from(faces_, k)) {
        if (e.kw < e.kv) continue;  // each pair once
        const bool clear = visible ? sees(*visible, e.v, e.w) : clear_segment(faces_.face(faces_.where(k)->face), e.v, e.w);
        if (clear) entries_.push_back({e});
      }
    }
  }

  void run() {
    for (;;) {
      Entry* best = nullptr;
      for (Entry& entry : entries_) {
        if (!entry.alive || !refresh(entry)) continue;
        if (!best || better(entry, *best)) best = &entry;
      }
      if (!best) return;
      best->alive = false;
      if (!faces_.split_if_no_worse(best->face, {{best->e.v, best->e.w}})) continue;
      for (Entry& entry : entries_) {
        if (entry.alive && crosses(entry.e, best->e)) entry.alive = false;
      }
    }
  }

 private:
  struct Entry {
    Eliminator e;
    bool alive = true;
    std::size_t face = static_cast<std::size_t>(-1);  // the face `side` was counted in
    std::size_t side = 0;
  };

  static bool sees(const std::vector<std::pair<Point, Point>>& visible, const RatPoint& v, const RatPoint& w) {
    const Point a = v.to_point(), b = w.to_point();
    return std::binary_search(visible.begin(), visible.end(), std::make_pair(std::min(a, b), std::max(a, b)));
  }

  static bool better(const Entry& a, const Entry& b) {
    if (a.side != b.side) return a.side < b.side;
    const int c = cmp(a.e.length2, b.e.length2);
    if (c != 0) return c < 0;
    return a.e.kv != b.e.kv ? a.e.kv < b.e.kv : a.e.kw < b.e.kw;
  }

  // Interior contact only: eliminators sharing an end point (where rings touch) merely touch.
  static bool crosses(const Eliminator& a, const Eliminator& b) {
    if (a.v == b.v || a.v == b.w || a.w == b.v || a.w == b.w) return false;
    return segments_intersect(a.v, a.w, b.v, b.w);
  }

  // Still an eliminator (both ends reflex, in one face); recounts the side if its face changed.
  bool refresh(Entry& entry) {
    const std::optional<FaceSet::Where> wv = faces_.where(entry.e.kv), ww = faces_.where(entry.e.kw);
    if (!wv || !ww || wv->face != ww->face) {
      entry.alive = false;
      return false;
    }
    if (entry.face != wv->face) {
      entry.face = wv->face;
      entry.side = side_count(wv->face, wv->at, ww->at);
    }
    return true;
  }

  // Per face, prefix sums over each cycle c (edge k runs from position k to k + 1):
  // reflex[c][i], the reflex positions among the first i; area[c][i], twice the signed area
  // terms x_k y_{k+1} - x_{k+1} y_k of the first i edges; crossing[c][h][i], how many of the
  // first i edges locate's crossing rule counts for the first vertex of cycle h. Point location
  // of that vertex in a ring made of an arc of c and the chord is then the parity of a range.
  struct FaceInfo {
    std::vector<std::vector<std::size_t>> reflex;
    std::vector<std::vector<mpq_class>> area;
    std::vector<std::vector<std::vector<std::uint32_t>>> crossing;
  };

  // locate's rule for one edge: exactly one end strictly above p, and p on the proper side.
  static bool crossing(const RatPoint& a, const RatPoint& b, const RatPoint& p) {
    const bool a_above = compare_y(a, p) == Sign::Positive, b_above = compare_y(b, p) == Sign::Positive;
    if (a_above == b_above) return false;
    const Sign o = orientation(a, b, p);
    return b_above ? o == Sign::Positive : o == Sign::Negative;
  }

  const FaceInfo& info(std::size_t id) {
    auto [it, fresh] = info_.try_emplace(id);
    if (!fresh) return it->second;
    FaceInfo& fi = it->second;
    const Face& face = faces_.face(id);
    const std::size_t cycles = face.cycles.size();
    fi.reflex.resize(cycles);
    for (std::size_t c = 0; c < cycles; ++c) fi.reflex[c].assign(face.cycles[c].size() + 1, 0);
    for (const auto& entry : faces_.reflex(id)) ++fi.reflex[entry.first.cycle][entry.first.index + 1];
    for (std::vector<std::size_t>& p : fi.reflex) {
      for (std::size_t i = 1; i < p.size(); ++i) p[i] += p[i - 1];
    }
    if (cycles == 1) return fi;
    fi.area.resize(cycles);
    fi.crossing.resize(cycles);
    for (std::size_t c = 0; c < cycles; ++c) {
      const RatRing& ring = face.cycles[c];
      const std::size_t m = ring.size();
      fi.area[c].assign(m + 1, 0);
      for (std::size_t k = 0; k < m; ++k) fi.area[c][k + 1] = fi.area[c][k] + shoelace_term(ring[k], ring[(k + 1) % m]);
      fi.crossing[c].resize(cycles);
      for (std::size_t h = 0; h < cycles; ++h) {
        if (h == c) continue;
        std::vector<std::uint32_t>& p = fi.crossing[c][h];
        p.assign(m + 1, 0);
        for (std::size_t k = 0; k < m; ++k) {
          p[k + 1] = p[k] + (crossing(ring[k], ring[(k + 1) % m], face.cycles[h][0]) ? 1 : 0);
        }
      }
    }
    return fi;
  }

  // Sum of a prefix array over the cyclic range of edges (or positions) i, i + 1, ..., j - 1.
  template <class T>
  static T range(const std::vector<T>& p, std::size_t i, std::size_t j) {
    const std::size_t m = p.size() - 1;
    return i <= j ? T(p[j] - p[i]) : T(p[m] - p[i] + p[j]);
  }

  std::size_t side_count(std::size_t id, const FacePosition& pv, const FacePosition& pw) {
    const std::size_t total = faces_.reflex(id).size();
    if (pv.cycle != pw.cycle) return total - 2;  // joins two cycles: no split (file comment)
    const FaceInfo& fi = info(id);
    const std::size_t c = pv.cycle, i = pv.index, j = pw.index;
    // Reflex positions strictly inside the arcs i -> j and j -> i.
    std::size_t side_a = range(fi.reflex[c], i + 1, j);
    std::size_t side_b = range(fi.reflex[c], j + 1, i);
    const Face& face = faces_.face(id);
    if (face.cycles.size() == 1) return std::min(side_a, side_b);
    // Ring a: the arc i -> j, closed by the chord j -> i; ring b: the arc j -> i and i -> j.
    // A side whose ring turns counter-clockwise is bounded by it and holds the other cycles
    // inside it; one whose ring turns clockwise (the chord cuts a pocket off a hole) holds
    // the rest. On the outer cycle both rings turn counter-clockwise.
    const RatPoint& v = face.cycles[c][i];
    const RatPoint& w = face.cycles[c][j];
    const mpq_class area_a = range(fi.area[c], i, j) + shoelace_term(w, v);
    const mpq_class area_b = fi.area[c].back() - area_a;
    const bool a_bounded = sgn(area_a) > 0, b_bounded = sgn(area_b) > 0;
    MSUM_CHECK(a_bounded || b_bounded);
    for (std::size_t h = 0; h < face.cycles.size(); ++h) {
      if (h == c) continue;
      const std::size_t reflex = fi.reflex[h].back();
      const bool chord_crossed = crossing(w, v, face.cycles[h][0]);
      const bool in_a = (range(fi.crossing[c][h], i, j) + (chord_crossed ? 1 : 0)) % 2 == 1;
      const bool in_b = (range(fi.crossing[c][h], j, i) + (chord_crossed ? 1 : 0)) % 2 == 1;
      if (a_bounded && in_a) {
        side_a += reflex;
      } else if (b_bounded && in_b) {
        side_b += reflex;
      } else {
        MSUM_CHECK(!(a_bounded && b_bounded));
        (a_bounded ? side_b : side_a) += reflex;
      }
    }
    return std::min(side_a, side_b);
  }

  FaceSet& faces_;
  std::vector<Entry> entries_;
  std::map<std::size_t, FaceInfo> info_;
};

}  // namespace

MethodOutput improved_angle_bisector(const PolygonWithHoles& polygon) {
  const Boundary boundary = make_boundary(polygon);
  const InputCorners corners(boundary);
  FaceSet faces(corners, initial_faces(boundary));
  for (std::size_t k = 0; k < corners.size(); ++k) {
    if (!faces.where(k) || take_eliminator(faces, k) == Outcome::Taken) continue;
    faces.add_ab_chord(k);
  }
  return faces.finish_with_ab();  // every face is convex by now: no AB chord is added
}

MethodOutput reflex_angle_bisector(const PolygonWithHoles& polygon) {
  const Boundary boundary = make_boundary(polygon);
  const InputCorners corners(boundary);
  FaceSet faces(corners, initial_faces(boundary));
  // Another pass can only take something a check (3) refused: chords never make a new pair of
  // reflex corners see each other, and corners change only where chords end (eliminated there).
  for (bool again = true; again;) {
    bool taken = false, refused = false;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      if (!faces.where(k)) continue;
      const Outcome outcome = take_eliminator(faces, k);
      taken = taken || outcome == Outcome::Taken;
      refused = refused || outcome == Outcome::Refused;
    }
    again = taken && refused;
  }
  return faces.finish_with_ab();
}

MethodOutput small_side_angle_bisector(const PolygonWithHoles& polygon) {
  const Boundary boundary = make_boundary(polygon);
  const InputCorners corners(boundary);
  FaceSet faces(corners, initial_faces(boundary));
  SmallSide(faces, corners.size(), visible_reflex_pairs(polygon)).run();
  return faces.finish_with_ab();
}

}  // namespace msum::decompose_detail
