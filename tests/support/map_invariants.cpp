// SPDX-License-Identifier: Apache-2.0
// Test support: exact checks of the planar map's invariants.
#include "support/map_invariants.hpp"

#include <sstream>

namespace msum::test {

std::string map_invariant_violation(const PlanarMap& map) {
  std::ostringstream why;
  const auto& he = map.halfedges();
  for (std::uint32_t h = 0; h < he.size(); ++h) {
    if (he[he[h].next].origin != map.target(h)) return (why << "next of " << h << " does not start at its target", why.str());
    if (he[he[h].next].face != he[h].face) return (why << "next of " << h << " has another face", why.str());
    if (he[h].face >= map.faces().size()) return (why << "halfedge " << h << " has no face", why.str());
  }
  const auto v = static_cast<long>(map.vertex_count()), e = static_cast<long>(map.edge_count());
  const auto f = static_cast<long>(map.faces().size()), c = static_cast<long>(map.component_count());
  if (v - e + f != 1 + c) return (why << "Euler: V " << v << " - E " << e << " + F " << f << " != 1 + C " << c, why.str());
  if (map.faces()[0].outer != PlanarMap::kNone) return "the unbounded face has an outer cycle";
  for (std::uint32_t l = 0; l < map.label_count(); ++l)
    if (map.winding(0, l) != 0) return "non-zero winding in the unbounded face";
  std::vector<RatPoint> interior;  // per bounded face, located all at once below
  for (std::uint32_t fi = 1; fi < map.faces().size(); ++fi) {
    const PlanarMap::Face& face = map.faces()[fi];
    const RatRing outer = map.cycle_points(face.outer);
    if (sgn(twice_signed_area(outer)) <= 0) return (why << "face " << fi << ": outer cycle not counter-clockwise", why.str());
    const RatPoint p = map.interior_point(fi);
    if (locate(outer, p) != Location::Inside) return (why << "face " << fi << ": interior point " << p.to_string() << " not inside its outer cycle", why.str());
    for (std::uint32_t k = 0; k < face.hole_count; ++k) {
      const RatRing hole = map.cycle_points(map.hole_halfedges()[face.first_hole + k]);
      if (sgn(twice_signed_area(hole)) > 0) return (why << "face " << fi << ": hole cycle counter-clockwise", why.str());
      if (hole.size() >= 3 && sgn(twice_signed_area(hole)) != 0 && locate(hole, p) != Location::Outside) {
        return (why << "face " << fi << ": interior point inside a hole", why.str());
      }
    }
    interior.push_back(p);
  }
  const std::vector<MapLocation> at = map.locate(interior);
  for (std::uint32_t fi = 1; fi < map.faces().size(); ++fi) {
    const MapLocation& where = at[fi - 1];
    if (where.kind != MapLocation::Kind::Face || where.index != fi) return (why << "face " << fi << ": its interior point locates elsewhere", why.str());
  }
  for (std::uint32_t h = 0; h < he.size() && map.windings_defined(); ++h) {
    const std::uint32_t edge = h / 2;
    for (std::uint32_t l = 0; l < map.label_count(); ++l) {
      const int d = static_cast<int>(map.forward(edge, l)) - static_cast<int>(map.backward(edge, l));
      const int expect = (h % 2 == 0) ? d : -d;
      if (map.winding(he[h].face, l) - map.winding(he[PlanarMap::twin(h)].face, l) != expect) {
        return (why << "label " << l << " windings inconsistent across halfedge " << h, why.str());
      }
    }
  }
  return {};
}

}  // namespace msum::test
