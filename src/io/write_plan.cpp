// SPDX-License-Identifier: Apache-2.0
// Exact JSON of the applications' answers: a motion plan (reachability, the path, its length),
// a separation (the vector and its squared length) and a single containment placement.
#include <cmath>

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

std::string write_separation_json(const Separation& s, const RatPoint* direction) {
  std::string out = "{\n  \"overlapping\": ";
  out += s.overlapping ? "true" : "false";
  if (direction != nullptr) {
    out += ",\n  \"direction\": ";
    detail::append_point(out, *direction);
  }
  out += ",\n  \"vector\": ";
  detail::append_point(out, s.vector);
  out += ",\n  \"length2\": \"" + to_exact_string(s.length2) + "\"";
  out += ",\n  \"length\": " + to_double_string(std::sqrt(s.length2.get_d()));
  out += "\n}\n";
  return out;
}

std::string write_placement_json(const std::optional<RatPoint>& placement) {
  if (!placement) return "{\"fits\": false}\n";
  std::string out = "{\"fits\": true, \"placement\": ";
  detail::append_point(out, *placement);
  return out + "}\n";
}

}  // namespace msum
