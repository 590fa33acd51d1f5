// SPDX-License-Identifier: Apache-2.0
// Cuts labelled weighted segments at all mutual intersections (paper Section 2, arrangement algorithm).
//
// Steps: (1) orient every segment from its lexicographically smaller endpoint (endpoints are
// indices into a point pool), and its support line the same way; (2) sweep the segments in order of the left end of their bounding
// box and test each pair whose boxes overlap exactly, recording on each segment the points that
// split it: endpoints of the other segment (T-junctions, overlaps) without any construction,
// and a constructed point only for a proper crossing; (3) sort the pool lexicographically and
// merge equal points into vertices, so vertex indices follow the lexicographic order; (4) cut
// each segment at its sorted split vertices and merge equal edges, adding up each label's
// multiplicities per direction; the lowest-numbered input segment on an edge is its support.
// Side tests and crossings use the support lines: for pieces of input edges these are the
// input's own small integers, so the fixed-width paths of the kernel apply.
// Time O(n log n + B + I log I) for n segments, B overlapping box pairs, I intersections.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "arrangement/split_segments.hpp"
#include "arrangement/sweep_pairs.hpp"
#include "msum/error.hpp"

namespace msum::detail {

namespace {

struct Seg {
  std::uint32_t a, b;    // pool indices, a < b lexicographically
  std::uint32_t l0, l1;  // pool indices spanning its line, l0 < l1 lexicographically
  std::int32_t w;        // multiplicity a -> b (negative: b -> a)
  std::uint32_t label;
  std::uint32_t input;   // index in the input list
  std::uint32_t group;   // SupportedRings::groups
  double xlo, xhi, ylo, yhi;  // enclosing box, widened past the approximation error
};

// RatPoint approximations are within 2^-51 relative of the exact value (2^-49 leaves room).
double down(double v) { return v - std::fabs(v) * 0x1p-49 - 0x1p-1000; }
double up(double v) { return v + std::fabs(v) * 0x1p-49 + 0x1p-1000; }

// Chooses the candidate-pair search. The box scan costs about 1.5 ns per pair of segments whose
// x ranges overlap (X) plus 20 ns per pair whose boxes overlap (B); the Bentley-Ottmann sweep
// (sweep_pairs.cpp) about 30 ns per (n + k) log2 n, k the pairs that meet (measured by
// msum_sweep_bench on long nearly parallel segments, a fan, short random segments, a grid and
// star-shaped random polygons). X, B and k are estimated from 64 evenly spaced segments (X by
// binary search over the sorted left ends), k by a test in doubles (a cost estimate
// only: which pairs meet is decided exactly later). Many long segments whose boxes overlap but
// which rarely meet (nearly parallel or radial edges) choose the sweep; everyday inputs (short
// edges, or many crossings) keep the box scan.
bool approx_meet(const Seg& s, const Seg& t, const std::vector<RatPoint>& pool) {
  const RatPoint &a = pool[s.a], &b = pool[s.b], &c = pool[t.a], &d = pool[t.b];
  auto side = [](const RatPoint& p, const RatPoint& q, const RatPoint& r) {
    return (q.fx() - p.fx()) * (r.fy() - p.fy()) - (q.fy() - p.fy()) * (r.fx() - p.fx());
  };
  return side(a, b, c) * side(a, b, d) <= 0 && side(c, d, a) * side(c, d, b) <= 0;
}

bool use_sweep(const std::vector<Seg>& segs, const std::vector<RatPoint>& pool) {
  const std::size_t n = segs.size();
  if (n < 256) return false;
  // The segments are sorted by their left ends: the pairs overlapping segment i in x are the
  // segments after it whose left end is at most its right end.
  auto x_overlaps_end = [&](std::size_t i) {
    return static_cast<std::size_t>(
        std::upper_bound(segs.begin() + static_cast<std::ptrdiff_t>(i) + 1, segs.end(), segs[i].xhi,
                         [](double x, const Seg& s) { return x < s.xlo; }) - segs.begin());
  };
  const std::size_t step = std::max<std::size_t>(1, n / 64);
  double sampled = 0, sampled_x = 0, sampled_box = 0, sampled_meet = 0;
  for (std::size_t i = 0; i < n; i += step) {
    const std::size_t end = x_overlaps_end(i);
    ++sampled;
    sampled_x += static_cast<double>(end - i - 1);
    for (std::size_t j = i + 1; j < end; ++j) {
      if (segs[j].ylo > segs[i].yhi || segs[j].yhi < segs[i].ylo) continue;
      ++sampled_box;
      sampled_meet += approx_meet(segs[i], segs[j], pool);
    }
  }
  const double x_pairs = sampled_x * static_cast<double>(n) / sampled;
  if (x_pairs < 64.0 * static_cast<double>(n)) return false;  // the scan is near linear already
  const double box_pairs = sampled_x > 0 ? x_pairs * (sampled_box / sampled_x) : 0;
  const double meeting = sampled_x > 0 ? x_pairs * (sampled_meet / sampled_x) : 0;
  const double scan_cost = 1.5 * x_pairs + 20 * box_pairs;
  const double sweep_cost = 30 * (static_cast<double>(n) + meeting) * std::log2(static_cast<double>(n));
  return sweep_cost < scan_cost;
}

// A pool point's double approximation, for sorting: exact for small points (kExactDouble, and
// kFilterable), within 2^-51 relative when filterable (RatPoint's invariant).
constexpr std::uint32_t kExactDouble = 1, kFilterable = 2;
struct PoolKey {
  double x, y;
  std::uint32_t index;
  std::uint32_t flags;
};

// Sign(a - b) for one coordinate when the approximations prove it, else Zero (undecided, or equal
// when both are exact). Filter as the kernel's compare_x: |fa - fb| > 2^-50 (|fa| + |fb|) proves
// the sign, since each approximation is within 2^-51 of its value.
inline Sign filtered_sign(double a, double b, std::uint32_t fa, std::uint32_t fb) {
  const double d = a - b;
  if ((fa & fb & kExactDouble) != 0) return d < 0 ? Sign::Negative : d > 0 ? Sign::Positive : Sign::Zero;
  if ((fa & fb & kFilterable) == 0) return Sign::Zero;
  return std::fabs(d) > 0x1p-50 * (std::fabs(a) + std::fabs(b)) ? (d < 0 ? Sign::Negative : Sign::Positive) : Sign::Zero;
}

// Lexicographic order of two pool points by their keys; Zero when the keys cannot tell (an
// exact comparison decides) or when both are small and equal.
inline Sign compare_keys(const PoolKey& a, const PoolKey& b) {
  const Sign sx = filtered_sign(a.x, b.x, a.flags, b.flags);
  if (sx != Sign::Zero) return sx;
  if ((a.flags & b.flags & kExactDouble) == 0) return Sign::Zero;  // x undecided: exact
  return filtered_sign(a.y, b.y, a.flags, b.flags);
}

bool same_point(const PoolKey& ka, const PoolKey& kb, const RatPoint& a, const RatPoint& b) {
  if (compare_keys(ka, kb) != Sign::Zero) return false;
  if ((ka.flags & kb.flags & kExactDouble) != 0) return true;
  return compare_xy(a, b) == Sign::Zero;
}


std::vector<PoolKey> pool_keys(const std::vector<RatPoint>& pool, std::size_t first, std::size_t end) {
  std::vector<PoolKey> keys(end - first);
  for (std::size_t i = first; i < end; ++i) {
    const RatPoint& p = pool[i];
    keys[i - first] = {p.fx(), p.fy(), static_cast<std::uint32_t>(i),
                       p.is_small() ? kExactDouble | kFilterable : p.filterable() ? kFilterable : 0u};
  }
  return keys;
}

// Sorts keys lexicographically by their points: by the doubles alone when every key is exact (the
// common case: integer inputs), else by `less` (filtered, with an exact fallback).
template <class Less>
void sort_keys(std::vector<PoolKey>& keys, const Less& less) {
  const bool exact = std::all_of(keys.begin(), keys.end(), [](const PoolKey& k) { return (k.flags & kExactDouble) != 0; });
  if (exact) {
    std::sort(keys.begin(), keys.end(), [](const PoolKey& a, const PoolKey& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  } else {
    std::sort(keys.begin(), keys.end(), less);
  }
}

// Permutes the pool into the order of `keys` (position k receives point keys[k].index) in place
// and keeps the first of each run of equal points, so the pool becomes a list of distinct points
// in that order, with no second array of points. Returns each old index's new position.
std::vector<std::uint32_t> sort_and_merge(std::vector<RatPoint>& pool, const std::vector<PoolKey>& keys) {
  std::vector<std::uint32_t> vertex_of(pool.size());
  std::vector<std::uint32_t> from(pool.size());
  for (std::uint32_t k = 0; k < keys.size(); ++k) from[k] = keys[k].index;
  for (std::uint32_t k = 0; k < from.size(); ++k) {
    if (from[k] == k) continue;
    RatPoint held = std::move(pool[k]);
    std::uint32_t j = k;
    for (;;) {
      const std::uint32_t n = from[j];
      from[j] = j;
      if (n == k) {
        pool[j] = std::move(held);
        break;
      }
      pool[j] = std::move(pool[n]);
      j = n;
    }
  }
  std::uint32_t count = 0;
  for (std::uint32_t k = 0; k < keys.size(); ++k) {
    if (k == 0 || !same_point(keys[k - 1], keys[k], pool[count - 1], pool[k])) {
      if (count != k) pool[count] = std::move(pool[k]);
      ++count;
    }
    vertex_of[keys[k].index] = count - 1;
  }
  pool.resize(count);
  return vertex_of;
}

}  // namespace

SplitResult split_segments(std::vector<RatPoint> pool, const std::vector<IndexedSegment>& input,
                           const PlanarMapOptions& options, const std::vector<const RatPoint*>* lines,
                           bool keep_pool_vertices) {
  const std::uint32_t labels = options.labels;
  const bool drop_cancelled = options.drop_cancelled;
  // A segment's line points: in `lines` when given (they are no vertices), else in the pool.
  auto line_point = [&](std::uint32_t i) -> const RatPoint& { return lines ? *(*lines)[i] : pool[i]; };
  SplitResult out;
  out.labels = labels;
  auto by_point = [&](const PoolKey& a, const PoolKey& b) {
    const Sign s = compare_keys(a, b);
    return (s == Sign::Zero ? compare_xy(pool[a.index], pool[b.index]) : s) == Sign::Negative;
  };
  // Equal input points become one pool point first, so that segments meeting at a common end
  // are recognised by index, and their tests need no exact arithmetic (such points are exact
  // zeros of the side tests, which no filter can certify).
  std::vector<std::uint32_t> input_point;  // old pool index -> its distinct point
  {
    std::vector<PoolKey> keys = pool_keys(pool, 0, pool.size());
    sort_keys(keys, by_point);
    input_point = sort_and_merge(pool, keys);
  }
  const std::size_t distinct = pool.size();  // crossings are appended after these
  auto pool_point = [&](std::uint32_t i) { return input_point[i]; };
  // Line points in the pool are pool points too.
  auto line_index = [&](std::uint32_t i) { return lines ? i : input_point[i]; };
  std::vector<Seg> segs;
  segs.reserve(input.size());
  for (std::uint32_t k = 0; k < input.size(); ++k) {
    const IndexedSegment& s = input[k];
    if (s.weight == 0) continue;
    MSUM_CHECK(s.label < labels);
    const std::uint32_t source = pool_point(s.source), target = pool_point(s.target);
    if (source == target) continue;
    const RatPoint &p = pool[source], &q = pool[target];
    const bool forward = source < target;  // the pool is in lexicographic order
    Seg g;
    g.a = forward ? source : target;
    g.b = forward ? target : source;
    g.w = forward ? s.weight : -s.weight;
    g.label = s.label;
    g.input = k;
    g.group = s.group;
    if (s.line0 == kSameLine) {
      MSUM_CHECK(!lines);
      g.l0 = g.a;
      g.l1 = g.b;
    } else {
      const std::uint32_t l0 = line_index(s.line0), l1 = line_index(s.line1);
      const bool line_forward = compare_xy(line_point(l0), line_point(l1)) == Sign::Negative;
      g.l0 = line_forward ? l0 : l1;
      g.l1 = line_forward ? l1 : l0;
    }
    g.xlo = down(std::min(p.fx(), q.fx()));
    g.xhi = up(std::max(p.fx(), q.fx()));
    g.ylo = down(std::min(p.fy(), q.fy()));
    g.yhi = up(std::max(p.fy(), q.fy()));
    segs.push_back(g);
  }
  // Sweep order: by the left end of the box (segments stored in that order, for locality).
  std::sort(segs.begin(), segs.end(), [](const Seg& s, const Seg& t) { return s.xlo < t.xlo; });

  // (segment, pool index) of every split point found on a segment's interior or ends.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> splits;
  auto test_pair = [&](std::uint32_t i, std::uint32_t j) {
    const Seg& si = segs[i];
    const Seg& sj = segs[j];
    if (si.group == sj.group && si.group != SupportedRings::kNoGroup) return;  // meet at common ends only
    ++out.candidate_pairs;
    if (si.a == sj.a || si.a == sj.b || si.b == sj.a || si.b == sj.b) {
      // A shared endpoint (consecutive ring edges): they meet only there unless collinear and
      // pointing the same way, and then the nearer far end cuts the longer one.
      const std::uint32_t shared = (si.a == sj.a || si.a == sj.b) ? si.a : si.b;
      const std::uint32_t p = shared == si.a ? si.b : si.a;
      const std::uint32_t q = shared == sj.a ? sj.b : sj.a;
      if (p == q) return;  // the same segment twice: merged later
      const RatPoint &ps = pool[shared], &pp = pool[p], &pq = pool[q];
      if (orientation(line_point(si.l0), line_point(si.l1), pq) != Sign::Zero || dot_sign(ps, pp, pq) != Sign::Positive) return;
      // Both run from the shared end in one direction: the lexicographic order along it.
      const bool increasing = shared == si.a;  // from the smaller end towards larger points
      const bool p_nearer = (compare_xy(pp, pq) == Sign::Negative) == increasing;
      if (p_nearer) {
        splits.emplace_back(j, p);
      } else {
        splits.emplace_back(i, q);
      }
      return;
    }
    const RatPoint &a = pool[si.a], &b = pool[si.b], &c = pool[sj.a], &d = pool[sj.b];
    const RatPoint &la0 = line_point(si.l0), &la1 = line_point(si.l1), &lc0 = line_point(sj.l0), &lc1 = line_point(sj.l1);
    const Sign o1 = orientation(la0, la1, c), o2 = orientation(la0, la1, d);
    if (o1 != Sign::Zero && o1 == o2) return;
    const Sign o3 = orientation(lc0, lc1, a), o4 = orientation(lc0, lc1, b);
    if (o3 != Sign::Zero && o3 == o4) return;
    if (o1 == Sign::Zero && o2 == Sign::Zero) {
      // Collinear: each segment is cut by the other's endpoints that lie inside it.
      if (compare_xy(c, b) == Sign::Positive || compare_xy(a, d) == Sign::Positive) return;
      if (compare_xy(a, c) == Sign::Negative && compare_xy(c, b) == Sign::Negative) splits.emplace_back(i, sj.a);
      if (compare_xy(a, d) == Sign::Negative && compare_xy(d, b) == Sign::Negative) splits.emplace_back(i, sj.b);
      if (compare_xy(c, a) == Sign::Negative && compare_xy(a, d) == Sign::Negative) splits.emplace_back(j, si.a);
      if (compare_xy(c, b) == Sign::Negative && compare_xy(b, d) == Sign::Negative) splits.emplace_back(j, si.b);
      return;
    }
    if (o1 == Sign::Zero || o2 == Sign::Zero || o3 == Sign::Zero || o4 == Sign::Zero) {
      // They meet at an endpoint of one of them (shared endpoint or T-junction).
      if (o1 == Sign::Zero) splits.emplace_back(i, sj.a);
      if (o2 == Sign::Zero) splits.emplace_back(i, sj.b);
      if (o3 == Sign::Zero) splits.emplace_back(j, si.a);
      if (o4 == Sign::Zero) splits.emplace_back(j, si.b);
      return;
    }
    ++out.crossings;
    const auto p = static_cast<std::uint32_t>(pool.size());
    pool.push_back(line_intersection(la0, la1, lc0, lc1));
    splits.emplace_back(i, p);
    splits.emplace_back(j, p);
  };
  const bool sweep_pairs = options.pair_search == PairSearch::Sweep ||
                           (options.pair_search == PairSearch::Auto && use_sweep(segs, pool));
  if (sweep_pairs) {
    std::vector<SweepSegment> sweep(segs.size());
    for (std::size_t i = 0; i < segs.size(); ++i) sweep[i] = {segs[i].a, segs[i].b};
    for (const auto& [i, j] : intersecting_pairs(pool, sweep)) test_pair(i, j);
  } else {
    for (std::uint32_t i = 0; i < segs.size(); ++i) {
      const Seg& si = segs[i];
      for (std::uint32_t j = i + 1; j < segs.size(); ++j) {
        const Seg& sj = segs[j];
        if (sj.xlo > si.xhi) break;
        if (sj.ylo > si.yhi || sj.yhi < si.ylo) continue;
        test_pair(i, j);
      }
    }
  }

  // Merge equal points: vertex ids in lexicographic order. The input points are sorted and
  // distinct already; sort the crossings alone and merge the two lists.
  std::vector<PoolKey> keys = pool_keys(pool, distinct, pool.size());
  sort_keys(keys, by_point);
  {
    std::vector<PoolKey> merged(pool.size());
    const std::vector<PoolKey> inputs = pool_keys(pool, 0, distinct);
    std::merge(inputs.begin(), inputs.end(), keys.begin(), keys.end(), merged.begin(), by_point);
    keys = std::move(merged);
  }
  std::vector<std::uint32_t> vertex_of = sort_and_merge(pool, keys);
  std::vector<PoolKey>().swap(keys);
  out.vertices = std::move(pool);

  // Cut each segment at its split vertices (ascending ids = along the segment).
  for (auto& s : splits) s.second = vertex_of[s.second];
  std::sort(splits.begin(), splits.end());
  struct Piece {
    std::uint64_t key;  // (u << 32) | v
    std::uint32_t seg;  // index into segs
  };
  std::vector<Piece> pieces;
  pieces.reserve(segs.size() + splits.size());
  std::vector<std::uint32_t> cut;
  std::size_t k = 0;
  for (std::uint32_t i = 0; i < segs.size(); ++i) {
    cut.clear();
    cut.push_back(vertex_of[segs[i].a]);
    while (k < splits.size() && splits[k].first == i) cut.push_back(splits[k++].second);
    cut.push_back(vertex_of[segs[i].b]);
    std::sort(cut.begin(), cut.end());
    cut.erase(std::unique(cut.begin(), cut.end()), cut.end());
    MSUM_CHECK(cut.front() == vertex_of[segs[i].a] && cut.back() == vertex_of[segs[i].b]);
    for (std::size_t t = 0; t + 1 < cut.size(); ++t) {
      pieces.push_back({(static_cast<std::uint64_t>(cut[t]) << 32) | cut[t + 1], i});
    }
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>>().swap(splits);  // done with: lower the peak
  if (keep_pool_vertices) {
    out.pool_vertex.resize(input_point.size());
    for (std::size_t i = 0; i < input_point.size(); ++i) out.pool_vertex[i] = vertex_of[input_point[i]];
  } else {
    std::vector<std::uint32_t>().swap(vertex_of);
  }
  // Equal edges need only be adjacent (their counts add up, the support is the least input), so
  // the key alone orders them.
  std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.key < b.key; });
  out.edges.reserve(pieces.size());
  out.counts.reserve(pieces.size() * 2 * labels);
  std::vector<std::uint32_t> counts(2 * labels);
  for (std::size_t t = 0; t < pieces.size();) {
    const std::uint64_t key = pieces[t].key;
    std::fill(counts.begin(), counts.end(), 0u);
    std::uint32_t support = UINT32_MAX;
    for (; t < pieces.size() && pieces[t].key == key; ++t) {
      const Seg& g = segs[pieces[t].seg];
      if (g.w > 0) counts[2 * g.label] += static_cast<std::uint32_t>(g.w);
      else counts[2 * g.label + 1] += static_cast<std::uint32_t>(-g.w);
      support = std::min(support, g.input);
    }
    bool cancelled = true;
    for (std::uint32_t l = 0; l < labels && cancelled; ++l) cancelled = counts[2 * l] == counts[2 * l + 1];
    if (cancelled && drop_cancelled) continue;
    out.edges.push_back({static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key), support});
    out.counts.insert(out.counts.end(), counts.begin(), counts.end());
  }
  return out;
}

}  // namespace msum::detail
