// SPDX-License-Identifier: Apache-2.0
// Convex + convex by merging edge sequences by angle, O(m + n) (paper Section 2, Step 2; [25]).
//
// Each piece is cleaned of repeated and collinear vertices and started at its lowest (then
// leftmost) vertex, where its edge directions begin at angle >= 0 and increase to < 2 pi. The
// two edge sequences are merged by angle (equal angles combined into one edge), and the sum's
// vertices are the running sums from the sum of the two start vertices.
#include <algorithm>

#include "msum/error.hpp"
#include "msum/sum.hpp"

namespace msum {

namespace {

// Removes consecutive duplicates and collinear (180 degree) vertices of a convex ring.
RatRing strictly_convex(const RatRing& ring) {
  RatRing r;
  r.reserve(ring.size());
  for (const RatPoint& p : ring) {
    if (r.empty() || !(r.back() == p)) r.push_back(p);
  }
  while (r.size() > 1 && r.front() == r.back()) r.pop_back();
  bool changed = true;
  while (changed && r.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < r.size() && r.size() >= 3; ++i) {
      const RatPoint& prev = r[(i + r.size() - 1) % r.size()];
      const RatPoint& next = r[(i + 1) % r.size()];
      if (orientation(prev, r[i], next) == Sign::Zero) {
        r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        --i;
      }
    }
  }
  return r;
}

std::size_t lowest_vertex(const RatRing& r) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < r.size(); ++i) {
    Sign dy = compare_y(r[i], r[best]);
    if (dy == Sign::Negative || (dy == Sign::Zero && compare_x(r[i], r[best]) == Sign::Negative)) best = i;
  }
  return best;
}

std::vector<RatPoint> edge_vectors(const RatRing& r, std::size_t start) {
  std::vector<RatPoint> e;
  e.reserve(r.size());
  for (std::size_t k = 0; k < r.size(); ++k) {
    const RatPoint& p = r[(start + k) % r.size()];
    const RatPoint& q = r[(start + k + 1) % r.size()];
    e.push_back(q - p);
  }
  return e;
}

}  // namespace

ConvexPiece convex_sum(const ConvexPiece& a_in, const ConvexPiece& b_in) {
  const RatRing a = strictly_convex(a_in), b = strictly_convex(b_in);
  MSUM_CHECK(a.size() >= 3 && b.size() >= 3);
  const std::size_t sa = lowest_vertex(a), sb = lowest_vertex(b);
  const std::vector<RatPoint> ea = edge_vectors(a, sa), eb = edge_vectors(b, sb);
  const RatPoint origin(Point{0, 0});
  ConvexPiece out;
  out.reserve(a.size() + b.size());
  RatPoint cur = a[sa] + b[sb];
  std::size_t i = 0, j = 0;
  while (i < ea.size() || j < eb.size()) {
    out.push_back(cur);
    Sign s = i == ea.size() ? Sign::Positive
             : j == eb.size() ? Sign::Negative
                              : compare_angle(origin, ea[i], eb[j]);
    if (s == Sign::Negative) {
      cur = cur + ea[i++];
    } else if (s == Sign::Positive) {
      cur = cur + eb[j++];
    } else {
      cur = cur + ea[i++] + eb[j++];
    }
  }
  MSUM_CHECK(cur == out.front());
  // Start at the lexicographically smallest vertex.
  std::size_t best = 0;
  for (std::size_t k = 1; k < out.size(); ++k) {
    if (compare_xy(out[k], out[best]) == Sign::Negative) best = k;
  }
  std::rotate(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(best), out.end());
  return out;
}

}  // namespace msum
