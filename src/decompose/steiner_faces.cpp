// SPDX-License-Identifier: Apache-2.0
// Explicit faces for the Section 5.3 methods: cutting one face by chords, corners, visibility.
//
// A face is a list of cycles, outer first, such that the corner at every cycle position is the
// face near that point. The input's faces come from trace_faces (subdivision.cpp), grouped:
// a counter-clockwise cycle is the outer cycle of a face, and a clockwise cycle is a hole of the
// face whose outer cycle, among those holding one of its vertices strictly inside, has the least
// area (faces nest). Distinct cycles of one face share no point: the boundary of a face has one
// cycle per connected component, and tracing joins everything meeting at a point.
// Cutting a face by a chord p q (split_face takes the chords one after the other):
// (1) anchor both ends: at a vertex visit whose corner holds the chord's direction strictly, or
//     inside an edge that has the chord's other end on its left (the face's side); both tests
//     are exact, also where a cycle passes a point twice or a straight vertex was dropped;
// (2) ends on two cycles: the cycles are joined into one that walks the chord both ways (the
//     face is not split; the joined cycle is the outer one if either was);
// (3) ends on one cycle: it is cut into the cycles p..q and q..p, each closed by the chord. Cut
//     from the outer cycle, both bound faces, and each hole goes to the one holding its first
//     vertex. Cut from a hole, one part turns counter-clockwise (a pocket the chord cuts off: a
//     new face, with the holes inside it) and the other stays a hole of the face.
// The new corners at p and q are the two parts of the old ones, so the invariant holds. Straight
// vertices may stay on cycles (collinear Steiner points); pieces drop them at the end.
// Reflex corners of faces are always parts of reflex input corners: a chord ends on the inside
// of an edge or chord (two angles summing to 180) or at a vertex, splitting that vertex's corner,
// and at most one part of a corner below 360 degrees exceeds 180.
// AB inside a face (ab_run) shoots along the input corner's direction d = (v - u) + (v - w),
// also when earlier chords ended at v without eliminating it. Measure angles at v from the side
// toward w; the input corner spans (0, t), 180 < t < 360, and the directions that cut it into
// two convex angles form the closed sector [t - 180, 180], which holds d (a positive combination
// of v - u and v - w). A remaining reflex part (a, b) has b - a > 180, so a < t - 180 and
// b > 180: the sector lies inside it, and cuts it into a part of at most 180 - a <= 180 and one
// of at most b - (t - 180) <= 180. So d still eliminates v, as in angle_bisector.cpp.
// ab_run given the run `before` on the same face without the new chords reuses each earlier
// hit h while h still lies on a segment present (no chord that this run dropped or changed
// holds h): the first hit among fewer segments that still contain h is h, so only the chords
// this run added can come nearer (tested without constructions unless one meets the old chord).
// Complexity: a cut is O(m) for a face with m positions, plus O(h m) point location when the face
// has h holes; clear_segment is O(m); ab_run is O(m) per chord from scratch, O(changed chords)
// per chord when reusing. Predicates: the kernel's orientation, compare_xy, on_segment,
// in_segment_interior, segments_intersect, compare_angle (filtered, exact), ring_orientation and
// perpendicular (kernel_metrics.hpp), and shoot_ray.
#include "decompose/steiner_faces.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace msum::decompose_detail {

// ---- Corners ----------------------------------------------------------------------------------

bool is_reflex(const FaceCorner& c) { return orientation(c.apex, c.out, c.in) == Sign::Negative; }

bool points_into(const FaceCorner& c, const RatPoint& toward) {
  const Sign turn = orientation(c.apex, c.out, c.in);
  const Sign from_out = orientation(c.apex, c.out, toward);
  const Sign to_in = orientation(c.apex, toward, c.in);
  if (turn == Sign::Positive) return from_out == Sign::Positive && to_in == Sign::Positive;
  if (turn == Sign::Zero) return from_out == Sign::Positive;  // a straight corner: the left half-plane
  // Reflex: inside unless in the closed convex sector from `in` to `out`.
  return !(to_in != Sign::Positive && from_out != Sign::Positive);
}

bool splits_convex(const FaceCorner& c, const RatPoint& toward) {
  return orientation(c.apex, c.out, toward) != Sign::Negative && orientation(c.apex, toward, c.in) != Sign::Negative;
}

bool eliminated_by(const FaceCorner& c, const std::vector<RatPoint>& ends) {
  std::vector<RatPoint> around{c.out};
  for (const RatPoint& e : ends) {
    if (points_into(c, e)) around.push_back(e);
  }
  if (around.size() == 1) return false;
  std::sort(around.begin(), around.end(),
            [&](const RatPoint& a, const RatPoint& b) { return compare_angle(c.apex, a, b) == Sign::Negative; });
  auto first = std::find(around.begin(), around.end(), c.out);
  std::rotate(around.begin(), first, around.end());
  around.push_back(c.in);
  for (std::size_t i = 0; i + 1 < around.size(); ++i) {
    if (orientation(c.apex, around[i], around[i + 1]) == Sign::Negative) return false;
  }
  return true;
}

// ---- Faces ------------------------------------------------------------------------------------

FaceCorner Face::corner(const FacePosition& at) const {
  const RatRing& c = cycles[at.cycle];
  const std::size_t m = c.size();
  return FaceCorner{c[at.index], c[(at.index + 1) % m], c[(at.index + m - 1) % m]};
}

std::vector<Segment> Face::edges() const {
  std::vector<Segment> out;
  out.reserve(size());
  for (const RatRing& c : cycles) {
    for (std::size_t i = 0; i < c.size(); ++i) out.push_back({c[i], c[(i + 1) % c.size()]});
  }
  return out;
}

std::size_t Face::size() const {
  std::size_t n = 0;
  for (const RatRing& c : cycles) n += c.size();
  return n;
}

std::vector<FacePosition> Face::reflex_positions() const {
  std::vector<FacePosition> out;
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    for (std::size_t i = 0; i < cycles[c].size(); ++i) {
      if (is_reflex(corner({c, i}))) out.push_back({c, i});
    }
  }
  return out;
}

bool Face::is_convex() const { return cycles.size() == 1 && reflex_positions().empty(); }

namespace {

// p in the closed bounding box of the ring: not every vertex strictly on one side of p.
bool in_box(const RatRing& ring, const RatPoint& p) {
  bool all_left = true, all_right = true, all_below = true, all_above = true;
  for (const RatPoint& q : ring) {
    all_right = all_right && compare_x(q, p) == Sign::Positive;
    all_left = all_left && compare_x(q, p) == Sign::Negative;
    all_above = all_above && compare_y(q, p) == Sign::Positive;
    all_below = all_below && compare_y(q, p) == Sign::Negative;
  }
  return !(all_left || all_right || all_below || all_above);
}

// Groups traced cycles into faces (step 3 of the file comment).
std::vector<Face> faces_of_cycles(std::vector<RatRing> cycles) {
  std::vector<std::size_t> outer, holes;
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    const Sign s = ring_orientation(cycles[i]);
    MSUM_CHECK(s != Sign::Zero);
    (s == Sign::Positive ? outer : holes).push_back(i);
  }
  std::vector<Face> faces(outer.size());
  std::vector<std::size_t> face_of(cycles.size());
  for (std::size_t f = 0; f < outer.size(); ++f) face_of[outer[f]] = f;
  std::vector<mpq_class> area(holes.empty() ? 0 : cycles.size());
  for (std::size_t o : outer) {
    if (!holes.empty()) area[o] = twice_signed_area(cycles[o]);
  }
  for (std::size_t h : holes) {
    const RatPoint& p = cycles[h][0];
    std::optional<std::size_t> best;
    for (std::size_t o : outer) {
      if (best && area[o] >= area[*best]) continue;
      if (in_box(cycles[o], p) && locate(cycles[o], p) == Location::Inside) best = o;
    }
    MSUM_CHECK(best.has_value());
    face_of[h] = face_of[*best];
  }
  for (std::size_t o : outer) faces[face_of[o]].cycles.push_back(std::move(cycles[o]));
  for (std::size_t h : holes) faces[face_of[h]].cycles.push_back(std::move(cycles[h]));
  return faces;
}

}  // namespace

std::vector<Face> initial_faces(const Boundary& boundary) { return faces_of_cycles(trace_faces(boundary.edges, {})); }

namespace {

// Where a chord end lies on a face: at a vertex visit whose corner holds the chord's direction,
// or inside an edge with the chord's other end on the edge's left (the face's side).
struct Anchor {
  std::size_t cycle;
  std::size_t index;  // the vertex, or the edge from this vertex to the next
  bool on_vertex;
  // Twice the position along the cycle: 2 index at the vertex, 2 index + 1 inside the edge.
  std::size_t doubled() const { return 2 * index + (on_vertex ? 0 : 1); }
};

std::optional<Anchor> find_anchor(const Face& face, const RatPoint& p, const RatPoint& toward) {
  for (std::size_t c = 0; c < face.cycles.size(); ++c) {
    const RatRing& ring = face.cycles[c];
    const std::size_t m = ring.size();
    for (std::size_t i = 0; i < m; ++i) {
      const RatPoint& a = ring[i];
      if (a == p) {
        if (points_into(face.corner({c, i}), toward)) return Anchor{c, i, true};
        continue;
      }
      const RatPoint& b = ring[(i + 1) % m];
      if (in_segment_interior(p, a, b) && orientation(a, b, toward) == Sign::Positive) return Anchor{c, i, false};
    }
  }
  return std::nullopt;
}

// The vertices of `ring` strictly after doubled position `from` and strictly before from + span,
// going forward.
void walk(const RatRing& ring, std::size_t from, std::size_t span, RatRing& out) {
  const std::size_t m = ring.size();
  for (std::size_t k = from / 2 + 1; 2 * k < from + span; ++k) out.push_back(ring[k % m]);
}

// Chord p -> q, both ends on the face boundary, the open chord inside the face.
std::vector<Face> cut(Face face, const RatPoint& p, const RatPoint& q) {
  const std::optional<Anchor> ap = find_anchor(face, p, q), aq = find_anchor(face, q, p);
  MSUM_CHECK(ap.has_value() && aq.has_value());
  if (ap->cycle != aq->cycle) {
    // Two cycles joined by the chord, walked both ways: p, around the first cycle back to p,
    // q, around the second back to q. The face is not split.
    const RatRing& c1 = face.cycles[ap->cycle];
    const RatRing& c2 = face.cycles[aq->cycle];
    RatRing joined{p};
    walk(c1, ap->doubled(), 2 * c1.size(), joined);
    joined.push_back(p);
    joined.push_back(q);
    walk(c2, aq->doubled(), 2 * c2.size(), joined);
    joined.push_back(q);
    // The joined cycle is the outer one if either was, else a hole.
    Face out;
    const bool outer = ap->cycle == 0 || aq->cycle == 0;
    if (!outer) out.cycles.push_back(std::move(face.cycles[0]));
    out.cycles.push_back(std::move(joined));
    for (std::size_t c = 1; c < face.cycles.size(); ++c) {
      if (c != ap->cycle && c != aq->cycle) out.cycles.push_back(std::move(face.cycles[c]));
    }
    return {std::move(out)};
  }
  // One cycle cut in two: p, the vertices up to q, q; and q, the vertices up to p, p.
  const RatRing& ring = face.cycles[ap->cycle];
  const std::size_t twice_m = 2 * ring.size();
  const std::size_t from_p = ap->doubled(), from_q = aq->doubled();
  RatRing first{p}, second{q};
  walk(ring, from_p, (from_q + twice_m - from_p) % twice_m, first);
  first.push_back(q);
  walk(ring, from_q, (from_p + twice_m - from_q) % twice_m, second);
  second.push_back(p);
  // An outer cycle gives two outer cycles. A hole gives a hole and a pocket (an outer cycle).
  const bool first_outer = ring_orientation(first) == Sign::Positive;
  const bool second_outer = ring_orientation(second) == Sign::Positive;
  MSUM_CHECK(first_outer || second_outer);
  MSUM_CHECK(ap->cycle == 0 ? (first_outer && second_outer) : !(first_outer && second_outer));
  Face a, b;  // a: bounded by `first` (outer) or holding it (hole); b likewise for `second`
  if (ap->cycle == 0) {
    a.cycles.push_back(std::move(first));
    b.cycles.push_back(std::move(second));
  } else {
    Face& main = first_outer ? b : a;
    main.cycles.push_back(std::move(face.cycles[0]));
    main.cycles.push_back(first_outer ? std::move(second) : std::move(first));
    Face& pocket = first_outer ? a : b;
    pocket.cycles.push_back(first_outer ? std::move(first) : std::move(second));
  }
  // The other holes go to the side whose bounded part holds them.
  Face& bounded = ap->cycle == 0 ? a : (first_outer ? a : b);
  Face& rest = &bounded == &a ? b : a;
  for (std::size_t c = 1; c < face.cycles.size(); ++c) {
    if (c == ap->cycle) continue;
    const bool inside = locate(bounded.cycles[0], face.cycles[c][0]) == Location::Inside;
    (inside ? bounded : rest).cycles.push_back(std::move(face.cycles[c]));
  }
  return {std::move(a), std::move(b)};
}

}  // namespace

std::vector<Face> split_face(const Face& face, const std::vector<Segment>& chords) {
  std::vector<Face> parts{face};
  for (const Segment& chord : chords) {
    std::size_t k = 0;
    while (k < parts.size() && !find_anchor(parts[k], chord.a, chord.b)) ++k;
    MSUM_CHECK(k < parts.size());
    std::vector<Face> pieces = cut(std::move(parts[k]), chord.a, chord.b);
    parts[k] = std::move(pieces[0]);
    for (std::size_t i = 1; i < pieces.size(); ++i) parts.push_back(std::move(pieces[i]));
  }
  return parts;
}

bool clear_segment(const Face& face, const RatPoint& v, const RatPoint& w) {
  const bool v_small = v.is_small() && w.is_small();
  for (const RatRing& c : face.cycles) {
    const std::size_t m = c.size();
    for (std::size_t i = 0; i < m; ++i) {
      const RatPoint& a = c[i];
      const RatPoint& b = c[(i + 1) % m];
      if (v_small && a.is_small() && b.is_small()) {
        // Bounding boxes apart: no contact (exact on small integers).
        if (std::max(a.ix(), b.ix()) < std::min(v.ix(), w.ix()) ||
            std::min(a.ix(), b.ix()) > std::max(v.ix(), w.ix()) ||
            std::max(a.iy(), b.iy()) < std::min(v.iy(), w.iy()) ||
            std::min(a.iy(), b.iy()) > std::max(v.iy(), w.iy())) {
          continue;
        }
      }
      if (!segments_intersect(v, w, a, b)) continue;
      if (orientation(a, b, v) == Sign::Zero && orientation(a, b, w) == Sign::Zero) {
        // On one line: blocked unless they only share an endpoint (an edge at v or w pointing
        // away from the segment, as along a collinear chain of reflex vertices).
        const bool overlap = in_segment_interior(a, v, w) || in_segment_interior(b, v, w) ||
                             in_segment_interior(v, a, b) || in_segment_interior(w, a, b) ||
                             ((a == v || a == w) && (b == v || b == w));
        if (overlap) return false;
        continue;
      }
      // Crossing lines meet once: at v or w is fine (the segment leaves v into a corner of the
      // face and arrives at w), anywhere else blocks.
      if (!on_segment(v, a, b) && !on_segment(w, a, b)) return false;
    }
  }
  return true;
}

// ---- Input corners ----------------------------------------------------------------------------

InputCorners::InputCorners(const Boundary& boundary) {
  const std::vector<std::vector<Corner>> corners = region_corners(boundary);
  for (const std::vector<Corner>& ring : corners) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Corner& c = ring[i];
      if (!is_reflex(c)) continue;
      // |coordinates| < 2^34: no overflow (as in angle_bisector.cpp).
      const Point toward = c.apex + ((c.apex - c.in) + (c.apex - c.out));
      const bool convex_neighbours = !is_reflex(ring[(i + 1) % n]) && !is_reflex(ring[(i + n - 1) % n]);
      by_apex_.emplace_back(c.apex, entries_.size());
      entries_.push_back({c, RatPoint(toward), convex_neighbours});
    }
  }
  std::sort(by_apex_.begin(), by_apex_.end());
}

std::size_t InputCorners::index_of(const FaceCorner& fc) const {
  MSUM_CHECK(fc.apex.is_integer());
  const Point apex = fc.apex.to_point();
  auto it = std::lower_bound(by_apex_.begin(), by_apex_.end(), std::make_pair(apex, std::size_t{0}));
  MSUM_CHECK(it != by_apex_.end() && it->first == apex);
  if (std::next(it) == by_apex_.end() || std::next(it)->first != apex) return it->second;
  // Several reflex region corners at a point where rings touch: -(a + b), a and b the face
  // corner's side vectors, lies strictly inside the reflex face corner, hence inside exactly
  // one input corner.
  const RatPoint inside = fc.apex + (fc.apex - fc.out) + (fc.apex - fc.in);
  for (; it != by_apex_.end() && it->first == apex; ++it) {
    if (points_into(entries_[it->second].corner, inside)) return it->second;
  }
  throw InternalError("a reflex face corner outside every reflex input corner");
}

namespace {

bool on_any(const RatPoint& p, const std::vector<Segment>& segments) {
  for (const Segment& s : segments) {
    if (on_segment(p, s.a, s.b)) return true;
  }
  return false;
}

// The nearer of `hit` (a point on the ray from `from` through `toward`) and the first point of
// `extra` on that ray. Only segments meeting the segment from `from` to `hit` can come nearer
// (an exact test without constructions); if there are any, shoot_ray against them and a small
// segment crossing the ray at `hit`.
RatPoint nearer_hit(const RatPoint& from, const RatPoint& toward, const RatPoint& hit,
                    const std::vector<Segment>& extra) {
  std::vector<Segment> meeting;
  for (const Segment& s : extra) {
    if (s.a == from || s.b == from) continue;  // shoot_ray ignores these too
    if (segments_intersect(from, hit, s.a, s.b)) meeting.push_back(s);
  }
  if (meeting.empty()) return hit;
  const RatPoint n = perpendicular(from, toward);  // toward - from turned by 90 degrees
  meeting.push_back({hit + n, hit - n});
  const std::vector<Segment> none;
  return shoot_ray(from, toward, meeting, none);
}

}  // namespace

AbRun ab_run(const Face& face, const InputCorners& corners,
             const std::vector<std::pair<FacePosition, std::size_t>>& order, const std::vector<Segment>& placed,
             const AbRun* before) {
  const std::vector<Segment> edges = face.edges();
  std::vector<Segment> chords = placed;                          // everything a ray may stop at, besides the edges
  std::map<RatPoint, std::vector<RatPoint>, RatPointLess> ends;  // chord endpoint -> other ends
  for (const Segment& s : placed) {
    ends[s.a].push_back(s.b);
    ends[s.b].push_back(s.a);
  }
  // Against `before`: its chords so far that this run lacks, and this run's chords (and the
  // placed ones) that `before` lacks.
  std::vector<Segment> removed, added = placed;
  std::size_t next_old = 0;
  const std::vector<RatPoint> none;
  AbRun out;
  for (const auto& [at, k] : order) {
    const Segment* old = nullptr;
    if (before && next_old < before->size() && (*before)[next_old].k == k) old = &(*before)[next_old++].chord;
    const FaceCorner c = face.corner(at);
    auto it = ends.find(c.apex);
    if (eliminated_by(c, it == ends.end() ? none : it->second)) {
      if (old) removed.push_back(*old);
      continue;
    }
    // The input corner's AB direction splits every remaining reflex part of it into convex
    // angles (see the file comment).
    const RatPoint& toward = corners.ab_toward(k);
    MSUM_CHECK(points_into(c, toward) && splits_convex(c, toward));
    RatPoint hit;
    if (old && !on_any(old->b, removed)) {
      // The earlier run's first hit still lies on a segment present here: only the chords this
      // run added can come nearer.
      hit = nearer_hit(c.apex, toward, old->b, added);
    } else {
      hit = shoot_ray(c.apex, toward, edges, chords);
    }
    const Segment chord{c.apex, hit};
    if (!old || !(old->b == hit)) {
      if (old) removed.push_back(*old);
      added.push_back(chord);
    }
    ends[c.apex].push_back(hit);
    ends[hit].push_back(c.apex);
    chords.push_back(chord);
    out.push_back({k, chord});
  }
  if (before) MSUM_CHECK(next_old == before->size());
  return out;
}

std::vector<std::pair<FacePosition, std::size_t>> reflex_in_order(const Face& face, const InputCorners& corners) {
  std::vector<std::pair<FacePosition, std::size_t>> order;
  for (const FacePosition& at : face.reflex_positions()) order.emplace_back(at, corners.index_of(face.corner(at)));
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  return order;
}

std::vector<Segment> ab_chords(const Face& face, const InputCorners& corners,
                               const std::function<bool(std::size_t)>& take) {
  std::vector<std::pair<FacePosition, std::size_t>> order = reflex_in_order(face, corners);
  if (take) std::erase_if(order, [&](const auto& entry) { return !take(entry.second); });
  std::vector<Segment> chords;
  for (const AbShot& shot : ab_run(face, corners, order, {}, nullptr)) chords.push_back(shot.chord);
  return chords;
}

// ---- Face set ---------------------------------------------------------------------------------

FaceSet::FaceSet(const InputCorners& corners, std::vector<Face> faces) : corners_(corners), where_(corners.size()) {
  for (Face& f : faces) add(std::move(f));
}

std::size_t FaceSet::add(Face face) {
  const std::size_t id = faces_.size();
  std::vector<std::pair<FacePosition, std::size_t>> reflex = reflex_in_order(face, corners_);
  for (const auto& [at, k] : reflex) {
    MSUM_CHECK(!where_[k].has_value());
    where_[k] = Where{id, at};
  }
  faces_.push_back(std::move(face));
  reflex_.push_back(std::move(reflex));
  runs_.emplace_back();
  return id;
}

void FaceSet::remove(std::size_t id) {
  for (const auto& entry : reflex_[id]) where_[entry.second].reset();
  faces_[id].reset();
  reflex_[id].clear();
  runs_[id].reset();
}

std::vector<std::size_t> FaceSet::replace(std::size_t id, const std::vector<Segment>& chords) {
  std::vector<Face> parts = split_face(face(id), chords);
  remove(id);
  std::vector<std::size_t> ids;
  for (Face& f : parts) ids.push_back(add(std::move(f)));
  chords_ += chords.size();
  return ids;
}

void FaceSet::give_runs(const AbRun& run, const std::vector<std::size_t>& ids) {
  for (std::size_t id : ids) runs_[id].emplace();
  for (const AbShot& shot : run) {
    const std::optional<Where> at = where_[shot.k];
    MSUM_CHECK(at.has_value() && runs_[at->face].has_value());
    runs_[at->face]->push_back(shot);
  }
}

void FaceSet::split(std::size_t id, const std::vector<Segment>& chords) { replace(id, chords); }

void FaceSet::add_ab_chord(std::size_t k) {
  const Where at = *where_[k];
  const Face& f = face(at.face);
  const RatPoint apex = f.point(at.at);
  const std::vector<Segment> none;
  const Segment chord{apex, shoot_ray(apex, corners_.ab_toward(k), f.edges(), none)};
  std::optional<AbRun> rest = std::move(runs_[at.face]);
  const std::vector<std::size_t> ids = replace(at.face, {chord});
  if (!rest) return;
  // The AB run of the face starts with this very chord; the rest is the run of the parts.
  MSUM_CHECK(!rest->empty() && rest->front().k == k && rest->front().chord.b == chord.b);
  rest->erase(rest->begin());
  give_runs(*rest, ids);
}

bool FaceSet::split_if_no_worse(std::size_t id, const std::vector<Segment>& chords) {
  const AbRun& before = ab_run_of(id);
  AbRun after = ab_run(face(id), corners_, reflex_[id], chords, &before);
  if (chords.size() + after.size() > before.size()) return false;
  give_runs(after, replace(id, chords));
  return true;
}

const AbRun& FaceSet::ab_run_of(std::size_t id) {
  if (!runs_[id]) runs_[id] = ab_run(face(id), corners_, reflex_[id], {}, nullptr);
  return *runs_[id];
}

MethodOutput FaceSet::finish_with_ab() {
  MethodOutput out;
  for (std::size_t id = 0; id < faces_.size(); ++id) {
    if (!faces_[id]) continue;
    if (faces_[id]->is_convex()) {
      out.pieces.push_back(without_straight_vertices(faces_[id]->cycles[0]));
      continue;
    }
    std::vector<Segment> chords;
    for (const AbShot& shot : ab_run_of(id)) chords.push_back(shot.chord);
    chords_ += chords.size();
    for (Face& f : split_face(*faces_[id], chords)) {
      MSUM_CHECK(f.is_convex());
      out.pieces.push_back(without_straight_vertices(f.cycles[0]));
    }
  }
  out.chords = chords_;
  return out;
}

}  // namespace msum::decompose_detail
