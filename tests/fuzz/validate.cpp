// SPDX-License-Identifier: Apache-2.0
// Fuzz target: polygon validation, grid (from_rings) against exact (from_rat_rings), and the valid polygon's invariants.
#include "fuzz_support.hpp"

namespace {

using namespace msum;
using msum::fuzz::fail;

bool in_range(const std::vector<Ring>& rings) {
  for (const Ring& r : rings)
    for (const Point& p : r)
      if (!in_exact_range(p.x) || !in_exact_range(p.y)) return false;
  return true;
}

void run(fuzz::Bytes& in) {
  // The scale byte reaches the edge of the grid's range: 127 x 2^24 > kMaxAbsCoord = 2^31 - 1.
  std::uint8_t mode = in.u8();
  Coord scale = mode % 4 == 0 ? Coord{1} << 24 : mode % 4 == 1 ? Coord{1} << 16 : 1;
  std::vector<Ring> rings = fuzz::decode_rings(in, fuzz::Caps{4, 12, 24}, scale);
  std::vector<RatRing> rat_rings;
  for (const Ring& r : rings) rat_rings.push_back(fuzz::to_rat_ring(r, 1));

  Result<PolygonWithHoles> grid = PolygonWithHoles::from_rings(rings);
  Result<RatPolygonWithHoles> exact = from_rat_rings(rat_rings);
  if (!in_range(rings)) {
    // Another defect may be reported first (an empty ring before it, say), but never success.
    MSUM_FUZZ_CHECK(!grid, "a coordinate beyond kMaxAbsCoord was accepted");
    return;
  }
  // The same checks, codes and messages (polygon.hpp, from_rat_rings).
  if (grid.ok() != exact.ok()) {
    fail("from_rings and from_rat_rings disagree: " + (grid ? "exact says " + exact.error().describe()
                                                            : "grid says " + grid.error().describe()));
  }
  if (!grid) {
    MSUM_FUZZ_CHECK(grid.error().code == exact.error().code,
                    "different codes: grid " + grid.error().describe() + ", exact " + exact.error().describe());
    return;
  }
  const PolygonWithHoles& p = grid.value();
  MSUM_FUZZ_CHECK(p.outer().is_counter_clockwise(), "outer ring not counter-clockwise");
  mpq_class holes_area = 0;
  for (const Polygon& h : p.holes()) {
    MSUM_FUZZ_CHECK(!h.is_counter_clockwise(), "hole not clockwise");
    holes_area += h.area();
    for (const Point& v : h.vertices())
      MSUM_FUZZ_CHECK(locate(RatRing(fuzz::to_rat_ring(p.outer().vertices(), 1)), RatPoint(v)) != Location::Outside,
                      "hole vertex outside the outer ring");
  }
  MSUM_FUZZ_CHECK(p.area() > 0 && p.area() == p.outer().area() - holes_area, "area is not outer minus holes");
  // The exact validation orients the same rings the same way.
  mpq_class exact_area = twice_signed_area(exact.value().outer);
  for (const RatRing& h : exact.value().holes) exact_area += twice_signed_area(h);
  MSUM_FUZZ_CHECK(exact_area == 2 * p.area(), "from_rat_rings gives another area");
  MSUM_FUZZ_CHECK(exact.value().holes.size() == p.holes().size(), "from_rat_rings gives another hole count");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  msum::fuzz::Bytes in(data, size);
  return msum::fuzz::guarded([&] { run(in); });
}
