// SPDX-License-Identifier: Apache-2.0
// Exact JSON of a motion plan: reachability, the path's placements as exact strings, its length.
#include "io/json_out.hpp"
#include "msum/io.hpp"

namespace msum {

std::string write_plan_json(const PlanResult& r, const Scene& scene, bool shortest) {
  std::string out = "{\n  \"reachable\": ";
  out += r.reachable ? "true" : "false";
  out += ",\n  \"shortest\": ";
  out += shortest ? "true" : "false";
  out += ",\n  \"start\": ";
  detail::append_point(out, scene.start);
  out += ",\n  \"goal\": ";
  detail::append_point(out, scene.goal);
  if (r.reachable) {
    out += ",\n  \"path\": [";
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      out += i > 0 ? ", " : "";
      detail::append_point(out, r.path[i]);
    }
    out += "],\n  \"length\": " + to_double_string(r.length);
  }
  std::size_t forbidden_vertices = 0;
  for (const RatPolygonWithHoles& p : r.space.forbidden) {
    forbidden_vertices += p.outer.size();
    for (const RatRing& h : p.holes) forbidden_vertices += h.size();
  }
  const PlanStats& s = r.stats;
  out += ",\n  \"stats\": {\"cspace_polygons\": " + std::to_string(r.space.forbidden.size()) +
         ", \"cspace_vertices\": " + std::to_string(forbidden_vertices) +
         ", \"tight_segments\": " + std::to_string(r.space.tight.segments.size()) +
         ", \"tight_points\": " + std::to_string(r.space.tight.points.size()) + ", \"nodes\": " + std::to_string(s.nodes) +
         ", \"expanded\": " + std::to_string(s.expanded) + ", \"visibility_tests\": " + std::to_string(s.visibility_tests) +
         ", \"ms_cspace\": " + to_double_string(s.ms_cspace) + ", \"ms_free_space\": " + to_double_string(s.ms_free_space) +
         ", \"ms_search\": " + to_double_string(s.ms_search) + "}\n}\n";
  return out;
}

}  // namespace msum
