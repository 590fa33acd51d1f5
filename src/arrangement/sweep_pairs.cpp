// SPDX-License-Identifier: Apache-2.0
// Exact Bentley–Ottmann sweep reporting every pair of segments that share a point.
//
// Algorithm: Bentley & Ottmann, "Algorithms for reporting and counting geometric intersections",
// IEEE Trans. Computers C-28(9), 1979, in the degenerate-input form of de Berg, Cheong, van
// Kreveld & Overmars, Computational Geometry, 3rd ed., ch. 2.1 (FindIntersections and
// HandleEventPoint; Lemma 2.2 and Theorem 2.4).
//
// Each segment runs from its lexicographically smaller end lo to its larger end hi. A point
// sweep visits event points in lexicographic (x, then y) order: all segment ends, plus the
// proper crossings discovered between neighbours in the status. Lexicographic order is the
// order of x + eps y for an infinitesimal eps > 0, so the sweep "line" is tilted by eps: a
// vertical segment meets it in one point and is swept from its lower end (lo) to its upper
// end (hi), like any other segment (de Berg et al. treat vertical segments this way).
//
// Status: the segments s with lo(s) <= p < hi(s) for the last event p, ordered along the
// sweep line just after p. For two segments that both pass through p this is the order of
// their directions hi - lo, by cross_sign (all directions lie in the half-open half-plane of
// angles (-90, 90] degrees, where cross_sign is a total order; a vertical segment comes last);
// collinear segments through p (same line, same direction) are ordered by index, so the order
// is total and deterministic. A segment t that does not pass through p lies strictly below
// or above p where it crosses x = p.x, and orientation(lo(t), hi(t), p) says which.
//
// Comparator consistency: the std::set compares two segments only when one of them is being
// inserted, and segments are inserted only at an event p that they pass through (erasure goes
// by iterator). So every comparison made involves at least one segment through p, which the
// comparator knows from a per-segment stamp, and each case above is a single exact predicate
// (cross_sign or orientation). A comparison of two segments that both miss p would need the
// order of the previous events and is never made (MSUM_CHECK). Between two consecutive events
// no two status segments cross (every crossing is an event, Lemma 2.2), so the order built at
// p stays valid until the next event p'; and there the segments through p' form one
// contiguous run. At an end event it is found by lower_bound with orientation(lo, hi, p') as
// the key comparison (a vertical segment in the status always contains p': it has no point to
// the right of x = p.x), then a walk upwards. A crossing event remembers the two segments whose
// crossing it is, and the walk starts from one of them (their status nodes are kept): no
// predicate on the constructed point is zero, and so needs the exact fallback, unless a third
// segment passes through the crossing.
//
// HandleEventPoint(p): U = segments starting at p (from the sorted list of lo ends), C u L =
// the run of status segments through p (L: those with hi = p). Report pairs, erase the run,
// insert U u C in the order just after p, and test the new neighbours (the two around the
// gap when U u C is empty, else the lowest and highest new segment with the segments below
// and above): a proper crossing q > p becomes an event (constructed exactly with
// line_intersection, deduplicated by value in a std::map). Ends and touchings need no new
// event, since every end is an event already. The ends come from two sorted lists (by lo,
// by hi), the crossings from the map; the next event is the least of the three heads.
//
// Reporting: all segments of S = U u C u L contain p. Two of them on different lines through
// p share only p, so they are reported here and nowhere else. Two on one line (a collinear
// overlap, or ends touching) share an interval whose left end is the lo end of one of them,
// so they are reported only at the event where one of them starts (is in U). Grouping S by
// line (sorting by direction, as above) makes the work at p O(|S| log |S| + pairs reported).
// Segments of zero length (two point indices with equal values) are never in the status; at
// their event they pair with every segment of S and with each other.
//
// Every pair sharing a point is reported at the lexicographically smallest point they share,
// which is an event (an end, or a proper crossing, by Lemma 2.2), and exactly once (checked).
//
// Complexity: n segments, k reported pairs. Events: at most 2n ends and k crossings (each
// crossing point is shared by a pair reported there). Each segment in S(p) costs O(log n) in
// the status and the queue; sum over events of |S(p)| is O(n + k) (every segment of S(p)
// other than one pairs with another segment of S(p) in a pair that is charged at most four
// times: at the lo and hi end of each member, or at their one crossing). The pairs are sorted
// by two counting-sort passes, O(n + k). Total O((n + k) log n) time, O(n + k) space. Every
// decision is a kernel predicate (kernel.hpp: exact; its double filters answer only when their
// error bound proves the sign); no epsilon, no coordinate compared in doubles here.
#include "arrangement/sweep_pairs.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <set>

#include "msum/error.hpp"

namespace msum::detail {

namespace {

using Pair = std::pair<std::uint32_t, std::uint32_t>;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// The sweep point as a key for the heterogeneous status search.
struct AtPoint {
  const RatPoint* p;
};

/// A segment through the current event point, with whether it starts there.
struct Member {
  std::uint32_t seg;
  bool starts;
};

/// Sorts pairs of indices below n: two stable counting-sort passes (second, then first index),
/// O(k + n) for k pairs.
void sort_pairs(std::vector<Pair>& pairs, std::uint32_t n) {
  std::vector<Pair> buffer(pairs.size());
  std::vector<std::size_t> start(std::size_t{n} + 1);
  auto pass = [&](std::vector<Pair>& from, std::vector<Pair>& to, auto key) {
    std::fill(start.begin(), start.end(), 0);
    for (const Pair& q : from) ++start[key(q) + 1];
    for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
    for (const Pair& q : from) to[start[key(q)]++] = q;
  };
  pass(pairs, buffer, [](const Pair& q) { return q.second; });
  pass(buffer, pairs, [](const Pair& q) { return q.first; });
}

class Sweep {
 public:
  Sweep(const std::vector<RatPoint>& points, const std::vector<SweepSegment>& segments);
  Sweep(const Sweep&) = delete;  // the status comparator points back at this object
  Sweep& operator=(const Sweep&) = delete;
  std::vector<Pair> run();

  const RatPoint& lo(std::uint32_t s) const { return ends_of_[2 * std::size_t{s}]; }
  const RatPoint& hi(std::uint32_t s) const { return ends_of_[2 * std::size_t{s} + 1]; }

  /// Direction order of two segments through one point: by hi - lo, then by index.
  bool direction_less(std::uint32_t s, std::uint32_t t) const {
    const Sign c = cross_sign(lo(s), hi(s), lo(t), hi(t));
    return c != Sign::Zero ? c == Sign::Positive : s < t;
  }

  /// The status order just after the current event point (see the file comment).
  bool below(std::uint32_t s, std::uint32_t t) const {
    const bool s_through = stamp_[s] == event_, t_through = stamp_[t] == event_;
    if (s_through && t_through) return direction_less(s, t);
    MSUM_CHECK(s_through || t_through);
    if (s_through) {
      const Sign o = orientation(lo(t), hi(t), *point_);
      MSUM_CHECK(o != Sign::Zero);
      return o == Sign::Negative;  // the point (and s) below t
    }
    const Sign o = orientation(lo(s), hi(s), *point_);
    MSUM_CHECK(o != Sign::Zero);
    return o == Sign::Positive;  // the point (and t) above s
  }

 private:
  struct StatusLess {
    using is_transparent = void;
    const Sweep* sweep;
    bool operator()(std::uint32_t s, std::uint32_t t) const { return sweep->below(s, t); }
    bool operator()(std::uint32_t s, AtPoint q) const {
      return orientation(sweep->lo(s), sweep->hi(s), *q.p) == Sign::Positive;
    }
    bool operator()(AtPoint q, std::uint32_t s) const {
      return orientation(sweep->lo(s), sweep->hi(s), *q.p) == Sign::Negative;
    }
  };
  using Status = std::set<std::uint32_t, StatusLess>;
  /// A crossing event and the two segments whose proper crossing it is (both pass through it).
  using Crossings = std::map<RatPoint, Pair, RatPointLess>;

  void handle_event(const RatPoint& p, const Pair* crossing);
  bool through(std::uint32_t s, const RatPoint& p, const Pair* crossing) const {
    if (crossing != nullptr && (s == crossing->first || s == crossing->second)) return true;
    return orientation(lo(s), hi(s), p) == Sign::Zero;
  }
  void report();
  void test_crossing(std::uint32_t s, std::uint32_t t);
  void emit(std::uint32_t s, std::uint32_t t) { out_.emplace_back(std::min(s, t), std::max(s, t)); }

  std::vector<RatPoint> ends_of_;  ///< lo, hi of each segment, side by side (copies share the exact part)
  std::vector<bool> degenerate_;
  std::vector<std::uint32_t> starts_;  ///< all segments, by lo end
  std::vector<std::uint32_t> ends_;    ///< segments of positive length, by hi end
  std::size_t next_start_ = 0, next_end_ = 0;
  Crossings crossings_;  ///< discovered crossing events not yet handled
  Status status_;
  std::vector<Status::iterator> where_;  ///< each status segment's node
  std::vector<Status::node_type> spare_;  ///< nodes of erased segments, for reuse
  std::vector<std::uint64_t> stamp_;  ///< the last event whose point the segment passes through
  std::uint64_t event_ = 0;           ///< 64 bits: 2n + k events may exceed 2^32
  const RatPoint* point_ = nullptr;  ///< the current event point
  std::vector<Member> members_;      ///< S(p) minus zero-length segments, sorted by direction_less
  std::vector<std::uint32_t> points_here_, starting_, others_;  // scratch of handle_event, report
  std::vector<Pair> out_;
};

Sweep::Sweep(const std::vector<RatPoint>& points, const std::vector<SweepSegment>& segments)
    : status_(StatusLess{this}) {
  MSUM_CHECK(segments.size() < kNone);
  const auto n = static_cast<std::uint32_t>(segments.size());
  ends_of_.reserve(2 * std::size_t{n});
  degenerate_.resize(n);
  stamp_.assign(n, 0);
  where_.resize(n);
  for (std::uint32_t s = 0; s < n; ++s) {
    const SweepSegment& g = segments[s];
    MSUM_CHECK(g.a < points.size() && g.b < points.size());
    const Sign order = compare_xy(points[g.a], points[g.b]);
    ends_of_.push_back(points[order == Sign::Positive ? g.b : g.a]);
    ends_of_.push_back(points[order == Sign::Positive ? g.a : g.b]);
    degenerate_[s] = order == Sign::Zero;
    starts_.push_back(s);
    if (!degenerate_[s]) ends_.push_back(s);
  }
  std::sort(starts_.begin(), starts_.end(), [&](std::uint32_t s, std::uint32_t t) {
    const Sign c = compare_xy(lo(s), lo(t));
    return c != Sign::Zero ? c == Sign::Negative : s < t;
  });
  std::sort(ends_.begin(), ends_.end(), [&](std::uint32_t s, std::uint32_t t) {
    const Sign c = compare_xy(hi(s), hi(t));
    return c != Sign::Zero ? c == Sign::Negative : s < t;
  });
}

std::vector<Pair> Sweep::run() {
  for (;;) {
    // The next event: the smallest of the heads of the three event streams.
    const RatPoint* next = nullptr;
    if (next_start_ < starts_.size()) next = &lo(starts_[next_start_]);
    if (next_end_ < ends_.size() && (next == nullptr || compare_xy(hi(ends_[next_end_]), *next) == Sign::Negative)) {
      next = &hi(ends_[next_end_]);
    }
    if (!crossings_.empty() && (next == nullptr || compare_xy(crossings_.begin()->first, *next) != Sign::Positive)) {
      Crossings::node_type node = crossings_.extract(crossings_.begin());  // alive during the event
      handle_event(node.key(), &node.mapped());
    } else if (next != nullptr) {
      handle_event(*next, nullptr);
    } else {
      break;
    }
  }
  MSUM_CHECK(status_.empty());
  sort_pairs(out_, static_cast<std::uint32_t>(degenerate_.size()));
  MSUM_CHECK(std::adjacent_find(out_.begin(), out_.end()) == out_.end());
  return std::move(out_);
}

void Sweep::handle_event(const RatPoint& p, const Pair* crossing) {
  ++event_;
  point_ = &p;
  members_.clear();
  points_here_.clear();
  for (; next_start_ < starts_.size() && compare_xy(lo(starts_[next_start_]), p) == Sign::Zero; ++next_start_) {
    const std::uint32_t s = starts_[next_start_];
    if (degenerate_[s]) {
      points_here_.push_back(s);
    } else {
      members_.push_back({s, true});
    }
  }
  while (next_end_ < ends_.size() && compare_xy(hi(ends_[next_end_]), p) == Sign::Zero) ++next_end_;

  // C u L: the status segments through p, one run in the order just before p. A crossing
  // event starts from a segment known to pass through p (no predicate on the constructed
  // point); an end event from a binary search.
  Status::iterator first, last;
  if (crossing != nullptr) {
    first = where_[crossing->first];
    while (first != status_.begin() && through(*std::prev(first), p, crossing)) --first;
    last = std::next(where_[crossing->first]);
  } else {
    first = last = status_.lower_bound(AtPoint{&p});
  }
  while (last != status_.end() && through(*last, p, crossing)) ++last;
  const std::uint32_t below_seg = first == status_.begin() ? kNone : *std::prev(first);
  const std::uint32_t above_seg = last == status_.end() ? kNone : *last;
  while (first != last) {
    members_.push_back({*first, false});
    spare_.push_back(status_.extract(first++));
  }
  for (const Member& m : members_) stamp_[m.seg] = event_;
  MSUM_CHECK(crossing == nullptr || stamp_[crossing->second] == event_);
  std::sort(members_.begin(), members_.end(),
            [this](const Member& s, const Member& t) { return direction_less(s.seg, t.seg); });

  report();

  // U u C back into the status in the order just after p (members_ is that order already),
  // each immediately before `last`.
  std::uint32_t lowest = kNone, highest = kNone;
  for (const Member& m : members_) {
    if (!m.starts && compare_xy(hi(m.seg), p) == Sign::Zero) continue;  // in L: ends at p
    if (spare_.empty()) {
      where_[m.seg] = status_.insert(last, m.seg);
    } else {
      Status::node_type node = std::move(spare_.back());
      spare_.pop_back();
      node.value() = m.seg;
      where_[m.seg] = status_.insert(last, std::move(node));
    }
    if (lowest == kNone) lowest = m.seg;
    highest = m.seg;
  }
  if (lowest == kNone) {
    if (below_seg != kNone && above_seg != kNone) test_crossing(below_seg, above_seg);
  } else {
    if (below_seg != kNone) test_crossing(below_seg, lowest);
    if (above_seg != kNone) test_crossing(highest, above_seg);
  }
}

void Sweep::report() {
  for (std::size_t i = 0; i < points_here_.size(); ++i) {
    for (std::size_t j = i + 1; j < points_here_.size(); ++j) emit(points_here_[i], points_here_[j]);
    for (const Member& m : members_) emit(points_here_[i], m.seg);
  }
  // Groups: runs of members_ on one line through p.
  for (std::size_t g = 0; g < members_.size();) {
    std::size_t e = g + 1;
    while (e < members_.size() &&
           cross_sign(lo(members_[g].seg), hi(members_[g].seg), lo(members_[e].seg), hi(members_[e].seg)) == Sign::Zero) {
      ++e;
    }
    // Different lines: they share p only.
    for (std::size_t i = g; i < e; ++i) {
      for (std::size_t j = e; j < members_.size(); ++j) emit(members_[i].seg, members_[j].seg);
    }
    // One line: the pairs with a member that starts here (the left end of their overlap).
    starting_.clear();
    others_.clear();
    for (std::size_t i = g; i < e; ++i) (members_[i].starts ? starting_ : others_).push_back(members_[i].seg);
    for (std::size_t i = 0; i < starting_.size(); ++i) {
      for (std::size_t j = i + 1; j < starting_.size(); ++j) emit(starting_[i], starting_[j]);
      for (std::uint32_t o : others_) emit(starting_[i], o);
    }
    g = e;
  }
}

void Sweep::test_crossing(std::uint32_t s, std::uint32_t t) {
  const RatPoint &a = lo(s), &b = hi(s), &c = lo(t), &d = hi(t);
  const Sign o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  if (o1 == Sign::Zero || o2 == Sign::Zero || o1 == o2) return;  // no proper crossing
  const Sign o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o3 == Sign::Zero || o4 == Sign::Zero || o3 == o4) return;
  RatPoint q = line_intersection(a, b, c, d);
  if (compare_xy(q, *point_) == Sign::Positive) crossings_.try_emplace(std::move(q), s, t);
}

}  // namespace

std::vector<Pair> intersecting_pairs(const std::vector<RatPoint>& points, const std::vector<SweepSegment>& segments) {
  return Sweep(points, segments).run();
}

}  // namespace msum::detail
