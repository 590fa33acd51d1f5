// SPDX-License-Identifier: Apache-2.0
// JSON lines of a nesting instance's no-fit and inner-fit polygons, exact.
#include <nlohmann/json.hpp>

#include "io/json_out.hpp"
#include "msum/io.hpp"

namespace msum {

namespace {

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

void append_polygons(std::string& out, const RatPolygonSet& polygons) {
  out += "\"polygons\": [";
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    if (i > 0) out += ',';
    detail::append_polygon(out, polygons[i]);
  }
  out += "], \"area\": \"" + to_exact_string(area(polygons)) + "\", \"tight\": ";
}

void append_oriented(std::string& out, const NestingInstance& instance, const OrientedItem& o) {
  out += "{\"item\": " + quoted(instance.items[o.item].id) + ", \"orientation\": \"" +
         to_exact_string(instance.items[o.item].orientations[o.orientation]) + "\"}";
}

}  // namespace

std::string write_nfp_header(const NfpSet& set, const NestingInstance& instance, double tolerance_degrees) {
  std::string out = "{\"type\": \"instance\", \"name\": " + quoted(instance.name) +
                    ", \"items\": " + std::to_string(instance.items.size()) + ", \"oriented_items\": [";
  for (std::size_t k = 0; k < set.oriented.size(); ++k) {
    const OrientedItem& o = set.oriented[k];
    if (k > 0) out += ", ";
    out += "{\"item\": " + quoted(instance.items[o.item].id) + ", \"orientation\": \"" +
           to_exact_string(o.rotation.degrees) + "\", \"cos\": \"" + to_exact_string(o.rotation.cos) + "\", \"sin\": \"" +
           to_exact_string(o.rotation.sin) + "\", \"exact\": " + (o.rotation.exact ? "true" : "false") +
           ", \"error_degrees\": " + to_double_string(o.rotation.error_degrees) + ", \"reference\": ";
    detail::append_point(out, o.shape[0]);
    out += "}";
  }
  out += "], \"tolerance_degrees\": " + to_double_string(tolerance_degrees) + ", \"strip_length\": \"" +
         to_exact_string(set.strip_length) + "\"";
  if (instance.strip_height) out += ", \"strip_height\": \"" + to_exact_string(*instance.strip_height) + "\"";
  out += ", \"nfps\": " + std::to_string(set.nfps.size()) + ", \"sums\": " + std::to_string(set.sums) +
         ", \"from_cache\": " + std::to_string(set.from_cache) + "}\n";
  return out;
}

std::string write_nfp_line(const NfpSet& set, const NestingInstance& instance, const NoFitPolygon& nfp) {
  std::string out = "{\"type\": \"nfp\", \"a\": ";
  append_oriented(out, instance, set.oriented[nfp.a]);
  out += ", \"b\": ";
  append_oriented(out, instance, set.oriented[nfp.b]);
  out += ", ";
  append_polygons(out, nfp.polygons);
  detail::append_tight_object(out, nfp.tight);
  out += "}\n";
  return out;
}

std::string write_ifp_line(const NfpSet& set, const NestingInstance& instance, const InnerFit& ifp) {
  std::string out = "{\"type\": \"ifp\", \"b\": ";
  append_oriented(out, instance, set.oriented[ifp.oriented]);
  out += ", ";
  append_polygons(out, ifp.polygons);
  detail::append_tight_object(out, ifp.tight);
  out += "}\n";
  return out;
}

std::string write_nfp_lines(const NfpSet& set, const NestingInstance& instance, double tolerance_degrees) {
  std::string out = write_nfp_header(set, instance, tolerance_degrees);
  for (const NoFitPolygon& nfp : set.nfps) out += write_nfp_line(set, instance, nfp);
  for (const InnerFit& ifp : set.ifps) out += write_ifp_line(set, instance, ifp);
  return out;
}

}  // namespace msum
