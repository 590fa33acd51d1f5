// SPDX-License-Identifier: Apache-2.0
// msum serve's API: reads the request JSON, runs the CLI's computation under a Budget, answers its JSON.
#include "serve_api.hpp"

#include <stdexcept>
#include <string_view>
#include <vector>

#include "api_request.hpp"
#include "operations.hpp"

namespace msum::cli {

namespace {

using api::json;

// A point as write_json writes it: ["x", "y"], exact strings.
json exact_point(const RatPoint& v) { return json::array({to_exact_string(v.x()), to_exact_string(v.y())}); }

// The exact strings of a ring, as write_json writes coordinates.
json exact_ring(const RatRing& ring) {
  json out = json::array();
  for (const RatPoint& v : ring) out.push_back(exact_point(v));
  return out;
}

json exact_polygons(const std::vector<RatPolygonWithHoles>& polygons) {
  json out = json::array();
  for (const RatPolygonWithHoles& p : polygons) {
    json holes = json::array();
    for (const RatRing& h : p.holes) holes.push_back(exact_ring(h));
    json polygon = json::object();
    polygon["outer"] = exact_ring(p.outer);
    polygon["holes"] = std::move(holes);
    out.push_back(std::move(polygon));
  }
  return out;
}

// The "details" key of /api/sum: inputs, pieces and arrangement edges in input units, and notes.
std::string details_json(const Inputs& in, const SumResult& r) {
  json pieces_p = json::array(), pieces_q = json::array(), edges = json::array();
  for (const ConvexPiece& piece : r.pieces_p) pieces_p.push_back(exact_ring(piece));
  for (const ConvexPiece& piece : r.pieces_q) pieces_q.push_back(exact_ring(piece));
  for (const auto& [a, b] : r.arrangement_edges)
    edges.push_back(json::array({exact_point(a), exact_point(b)}));
  json details = json::object();
  details["p"] = exact_polygons(operand_polygons(in, 0));
  details["q"] = exact_polygons(operand_polygons(in, 1));
  details["pieces_p"] = std::move(pieces_p);
  details["pieces_q"] = std::move(pieces_q);
  details["arrangement_edges"] = std::move(edges);
  details["notes"] = in.notes;
  return details.dump();
}

// The CLI's JSON text with one more top-level key before its closing brace.
std::string with_key(std::string text, const std::string& key, const std::string& value) {
  const std::string_view end = "\n}\n";
  if (text.size() < end.size() || text.compare(text.size() - end.size(), end.size(), end) != 0)
    throw std::logic_error("the JSON writer's text does not end with a closing brace");
  text.resize(text.size() - end.size());
  return text + ",\n  \"" + key + "\": " + value + "\n}\n";
}

}  // namespace

namespace api {

ApiResponse sum_request(const json& request) {
  const std::vector<NamedText> texts = read_inputs(request, 2, 2);
  OptionReader o(request);
  auto options = read_sum_options(o);
  const bool tight = o.flag("tight", true);  // as the CLI's --format json
  const bool details = o.flag("details");
  auto input_options = read_input_options(o);
  o.finish();
  if (!input_options) return error_response(input_options.error());
  if (!options) return error_response(options.error());
  LoadOptions load;
  load.allow_point_or_segment = true;  // as msum sum
  auto inputs = load_texts(texts, input_options.value(), load);
  if (!inputs) return error_response(inputs.error());
  SumOptions sum_options = options.value();
  sum_options.keep_details = details;
  sum_options.tight_set = tight;
  sum_options.force_rational = force_rational(input_options.value());
  auto result = compute_sum(inputs.value(), sum_options);
  if (!result) return error_response(result.error());
  std::string text = sum_json(result.value());
  if (details) text = with_key(std::move(text), "details", details_json(inputs.value(), result.value()));
  return {200, std::move(text)};
}

ApiResponse decompose_request(const json& request) {
  const std::vector<NamedText> texts = read_inputs(request, 1, 2);
  OptionReader o(request);
  const std::string method_name = o.text("method");
  const std::string direction = o.text("direction");
  auto input_options = read_input_options(o);
  o.finish();
  if (!input_options) return error_response(input_options.error());
  if (method_name.empty()) return error_response(usage_error("option \"method\" is required: " + decomposition_names()));
  auto method = parse_decomposition_method(method_name);
  if (!method) return error_response(method.error());
  DecompositionOptions options;
  options.method = method.value();
  if (!direction.empty()) {
    auto d = parse_direction(direction);
    if (!d) return error_response(d.error());
    options.direction = d.value();
  }
  if (texts.size() == 2 && options.method != DecompositionMethod::Mixed)
    return error_response(usage_error("a second input is the partner of method mixed; it means nothing for " + method_name));
  LoadOptions load;
  auto inputs = load_texts(texts, input_options.value(), load);
  if (!inputs) return error_response(inputs.error());
  auto outcome = compute_decompose(inputs.value(), options);
  if (!outcome) return error_response(outcome.error());
  return {200, decompose_json(outcome.value())};
}

ApiResponse boolean_request(const json& request) {
  const std::vector<NamedText> texts = read_inputs(request, 2, 2);
  OptionReader o(request);
  const std::string op_name = o.text("op", "union");
  auto input_options = read_input_options(o);
  o.finish();
  if (!input_options) return error_response(input_options.error());
  const std::optional<BooleanOp> op = parse_boolean_op(op_name);
  if (!op) return error_response(usage_error("unknown op '" + op_name + "' (union, intersection, difference, xor)"));
  LoadOptions load;
  load.common_offset = true;  // op(A + t, B + t) = op(A, B) + t
  auto inputs = load_texts(texts, input_options.value(), load);
  if (!inputs) return error_response(inputs.error());
  return {200, boolean_json(boolean_inputs(inputs.value().mapping, *op))};
}

const std::vector<Operation>& operations() {
  static const std::vector<Operation> table{
      {"sum", sum_request},         {"decompose", decompose_request}, {"boolean", boolean_request},
      {"cspace", cspace_request},   {"plan", plan_request},           {"contain", contain_request},
      {"separate", separate_request}, {"nfp", nfp_request}};
  return table;
}

}  // namespace api

ApiResponse api_request(std::string_view operation, const std::string& body, const ApiLimits& limits) {
  for (const api::Operation& op : api::operations())
    if (op.name == operation) return api::run_request(body, limits, op.handle);
  return api_error(404, "no route POST /api/" + std::string(operation));
}

}  // namespace msum::cli
