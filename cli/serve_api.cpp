// SPDX-License-Identifier: Apache-2.0
// msum serve's API: reads the request JSON, runs the CLI's computation under a Budget, answers its JSON.
#include "serve_api.hpp"

#include <functional>
#include <new>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>
#include <vector>

#include "exit_codes.hpp"
#include "heap_accounting.hpp"
#include "inputs.hpp"
#include "method_options.hpp"
#include "msum/budget.hpp"
#include "operations.hpp"

namespace msum::cli {

namespace {

using nlohmann::json;

/// A request that is not what the API reads (HTTP 400).
struct BadRequest {
  std::string message;
};

json body_of(const std::string& error_message) {
  json body = json::object();
  body["error"] = error_message;
  return body;
}

ApiResponse error_response(const Error& e) {
  const int exit_code = exit_code_for(e.code);
  json body = body_of(e.describe());
  body["exit_code"] = exit_code;
  body["code"] = std::string(to_string(e.code));
  if (!e.file.empty()) body["file"] = e.file;
  if (e.polygon >= 0) body["polygon"] = e.polygon;
  if (e.ring >= 0) body["ring"] = e.ring;
  if (e.vertex >= 0) body["vertex"] = e.vertex;
  const int status = exit_code == kExitLimit ? 503 : exit_code == kExitInternal ? 500 : 422;
  return {status, body.dump() + "\n"};
}

Error usage_error(std::string message) {
  Error e;
  e.code = ErrorCode::Unsupported;
  e.message = std::move(message);
  return e;
}

// The "options" object of a request; every key must be read (finish() refuses the others).
class OptionReader {
 public:
  explicit OptionReader(const json& request) {
    if (auto it = request.find("options"); it != request.end()) {
      if (!it->is_object()) throw BadRequest{"\"options\" must be an object"};
      options_ = *it;
    }
  }
  std::string text(const char* key, std::string fallback = {}) {
    const json* v = find(key);
    if (v == nullptr) return fallback;
    if (!v->is_string()) throw BadRequest{std::string("option \"") + key + "\" must be a string"};
    return v->get<std::string>();
  }
  bool flag(const char* key, bool fallback = false) {
    const json* v = find(key);
    if (v == nullptr) return fallback;
    if (!v->is_boolean()) throw BadRequest{std::string("option \"") + key + "\" must be true or false"};
    return v->get<bool>();
  }
  std::optional<int> integer(const char* key) {
    const json* v = find(key);
    if (v == nullptr) return std::nullopt;
    if (!v->is_number_integer()) throw BadRequest{std::string("option \"") + key + "\" must be an integer"};
    return v->get<int>();
  }
  /// A feature selector: "N", "KEY=VALUE" or a non-negative integer (as --feature takes them).
  std::string selector(const char* key, std::string fallback = {}) {
    const json* v = find(key);
    if (v == nullptr) return fallback;
    return selector_value(*v, std::string("option \"") + key + "\"");
  }
  static std::string selector_value(const json& v, const std::string& what) {
    if (v.is_number_unsigned()) return std::to_string(v.get<unsigned long long>());
    if (v.is_string()) return v.get<std::string>();
    throw BadRequest{what + " must be a feature index (a non-negative integer) or a \"KEY=VALUE\" string"};
  }
  void finish() const {
    for (const auto& [key, value] : options_.items())
      if (used_.count(key) == 0) throw BadRequest{"unknown option \"" + key + "\""};
  }

 private:
  const json* find(const char* key) {
    used_.insert(key);
    auto it = options_.find(key);
    return it == options_.end() || it->is_null() ? nullptr : &*it;
  }
  json options_ = json::object();
  std::set<std::string, std::less<>> used_;
};

std::vector<NamedText> read_inputs(const json& request, std::size_t fewest, std::size_t most) {
  auto it = request.find("inputs");
  if (it == request.end() || !it->is_array()) throw BadRequest{"\"inputs\" must be an array of {\"name\", \"text\"}"};
  if (it->size() < fewest || it->size() > most) {
    const std::string count = fewest == most ? std::to_string(fewest) : std::to_string(fewest) + " or " + std::to_string(most);
    throw BadRequest{"expected " + count + " inputs, got " + std::to_string(it->size())};
  }
  std::vector<NamedText> texts;
  for (const json& input : *it) {
    if (!input.is_object() || !input.contains("name") || !input.contains("text") || !input["name"].is_string() ||
        !input["text"].is_string())
      throw BadRequest{"each input must be {\"name\": string, \"text\": string} (and optionally \"feature\")"};
    for (const auto& [key, value] : input.items())
      if (key != "name" && key != "text" && key != "feature") throw BadRequest{"unknown input key \"" + key + "\""};
    std::string feature;
    if (auto f = input.find("feature"); f != input.end() && !f->is_null())
      feature = OptionReader::selector_value(*f, "an input's \"feature\"");
    texts.push_back({input["name"].get<std::string>(), input["text"].get<std::string>(), std::move(feature)});
  }
  return texts;
}

// --scale, --snap, --feature and --path (an input's own "feature" overrides the option for it).
Result<InputOptions> read_input_options(OptionReader& o) {
  InputOptions in;
  if (std::optional<int> scale = o.integer("scale")) {
    if (*scale < 0 || *scale > kMaxScaleExponent)
      return usage_error("scale must be between 0 and " + std::to_string(kMaxScaleExponent));
    in.scale = *scale;
    in.scale_set = true;
  }
  in.snap = o.flag("snap");
  in.feature = o.selector("feature", "0");
  in.path = o.text("path", "auto");
  if (in.path != "auto" && in.path != "rational") return usage_error("path must be auto or rational (got '" + in.path + "')");
  return in;
}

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

ApiResponse sum_request(const json& request) {
  const std::vector<NamedText> texts = read_inputs(request, 2, 2);
  OptionReader o(request);
  MethodOptions m;
  m.method = o.text("method", "auto");
  m.decomposition = o.text("decomposition");
  m.decomposition_p = o.text("decomposition-p");
  m.decomposition_q = o.text("decomposition-q");
  m.direction = o.text("direction");
  m.union_method = o.text("union");
  const bool tight = o.flag("tight", true);  // as the CLI's --format json
  const bool details = o.flag("details");
  auto input_options = read_input_options(o);
  o.finish();
  if (!input_options) return error_response(input_options.error());
  if (!parse_sum_method(m.method))
    return error_response(usage_error("unknown method '" + m.method + "' (" + sum_method_names() + ")"));
  if (!m.union_method.empty() && !parse_union_method(m.union_method))
    return error_response(usage_error("unknown union '" + m.union_method + "' (" + union_method_names() + ")"));
  if (!m.decomposition.empty() && (!m.decomposition_p.empty() || !m.decomposition_q.empty()))
    return error_response(usage_error("decomposition excludes decomposition-p and decomposition-q"));
  auto options = to_sum_options(m);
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

// Parses the body, then runs `handle` under a Budget with the request time limit.
ApiResponse run_request(const std::string& body, const ApiLimits& limits,
                        const std::function<ApiResponse(const json&)>& handle) {
  // With a memory limit, the request's heap is counted from here: its parsed JSON included.
  std::optional<HeapBaseline> heap_zero;
  if (limits.max_memory_bytes) heap_zero.emplace();
  const json request = json::parse(body, nullptr, false);
  if (request.is_discarded()) return api_error(400, "the request body is not valid JSON");
  if (!request.is_object()) return api_error(400, "the request body must be a JSON object");
  Limits budget_limits;
  budget_limits.timeout = limits.request_timeout;
  if (limits.max_memory_bytes) {
    budget_limits.max_memory_bytes = limits.max_memory_bytes;
    budget_limits.memory_probe = &thread_heap_bytes;
  }
  Budget budget(budget_limits);
  const BudgetScope scope(&budget);
  try {
    return handle(request);
  } catch (const BadRequest& e) {
    return api_error(400, e.message);
  } catch (const InputError& e) {  // LimitExceeded among them: 503
    return error_response(e.error());
  } catch (const std::bad_alloc&) {
    const std::string& where = budget.unwound_at();
    Error e;
    e.code = ErrorCode::ResourceLimit;
    e.message = "out of memory" + (where.empty() ? std::string() : " while " + where);
    return error_response(e);
  } catch (const std::exception& e) {
    json out = body_of(std::string("internal error (a bug in msum): ") + e.what());
    out["exit_code"] = kExitInternal;
    return {500, out.dump() + "\n"};
  }
}

}  // namespace

ApiResponse api_sum(const std::string& body, const ApiLimits& limits) { return run_request(body, limits, sum_request); }
ApiResponse api_decompose(const std::string& body, const ApiLimits& limits) {
  return run_request(body, limits, decompose_request);
}
ApiResponse api_boolean(const std::string& body, const ApiLimits& limits) {
  return run_request(body, limits, boolean_request);
}

ApiResponse api_error(int status, const std::string& message) { return {status, body_of(message).dump() + "\n"}; }

}  // namespace msum::cli
