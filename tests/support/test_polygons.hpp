// SPDX-License-Identifier: Apache-2.0
// Small hand-made polygons and CGAL's test polygons on the grid, shared by the unit tests.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "msum/polygon.hpp"

namespace msum::testdata {

/// The CGAL test polygons the decomposition tests run on (file names in tests/data/cgal/test):
/// comb, fork, knife, random, star, chain, the pwh* polygons with holes, and the small ones.
const std::vector<std::string>& cgal_test_files();

/// A CGAL .dat polygon from tests/data/cgal/test (outer ring, then optionally the hole count and
/// the holes), read exactly (integers, p/q, decimals) by a parser independent of msum's io module
/// and scaled by the smallest power of ten that makes every coordinate an integer. Throws
/// std::runtime_error when the file cannot be read.
std::vector<Ring> load_cgal_test(const std::string& name);

/// Input vertices with a right turn (interior angle above 180 degrees), over every ring.
std::size_t reflex_count(const PolygonWithHoles& polygon);

/// Exact location of p in a set of polygons with holes, the union of its closed members: Inside
/// when inside some member, else Boundary when on one, else Outside.
Location locate_set(const RatPolygonSet& set, const RatPoint& p);

/// The axis-parallel rectangle [x0, x1] x [y0, y1], counter-clockwise.
Ring rect(Coord x0, Coord y0, Coord x1, Coord y1);

/// A comb: a spine 0 <= y <= 2 and `teeth` teeth of width 3 (gaps of width 1) at x = 4t with
/// heights height(t); the outer teeth are flush with the spine's ends.
Ring comb(int teeth, const std::function<Coord(int)>& height);
/// The comb with heights 5 + (7t mod 11).
Ring comb(int teeth);

/// Small hand-made rings (every |coordinate| <= 21) scaled by 10^8 and shifted by -10^9, near
/// the top of the exact range (|c| < 2^31); nullopt for larger rings, which would leave it.
std::optional<std::vector<Ring>> near_coordinate_limit(const std::vector<Ring>& rings);

}  // namespace msum::testdata
