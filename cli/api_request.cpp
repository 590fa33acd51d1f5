// SPDX-License-Identifier: Apache-2.0
// The API's shared request handling: strict reading of inputs and options, errors as the CLI's, the Budget.
#include "api_request.hpp"

#include <new>
#include <stdexcept>

#include "exit_codes.hpp"
#include "heap_accounting.hpp"
#include "msum/budget.hpp"

namespace msum::cli::api {

namespace {

using nlohmann::json;

// Error bodies keep their keys in the order written: "error" first.
nlohmann::ordered_json body_of(const std::string& error_message) {
  nlohmann::ordered_json body = nlohmann::ordered_json::object();
  body["error"] = error_message;
  return body;
}

}  // namespace

ApiResponse error_response(const Error& e) {
  const int exit_code = exit_code_for(e.code);
  auto body = body_of(e.describe());
  body["exit_code"] = exit_code;
  body["code"] = std::string(to_string(e.code));
  if (!e.file.empty()) body["file"] = e.file;
  if (e.polygon >= 0) body["polygon"] = e.polygon;
  if (e.ring >= 0) body["ring"] = e.ring;
  if (e.vertex >= 0) body["vertex"] = e.vertex;
  const int status = exit_code == kExitLimit ? 503 : exit_code == kExitInternal ? 500 : 422;
  return {status, body.dump() + "\n"};
}

OptionReader::OptionReader(const json& request) {
  if (auto it = request.find("options"); it != request.end()) {
    if (!it->is_object()) throw BadRequest{"\"options\" must be an object"};
    options_ = *it;
  }
}

std::string OptionReader::text(const char* key, std::string fallback) {
  const json* v = find(key);
  if (v == nullptr) return fallback;
  if (!v->is_string()) throw BadRequest{std::string("option \"") + key + "\" must be a string"};
  return v->get<std::string>();
}

bool OptionReader::flag(const char* key, bool fallback) {
  const json* v = find(key);
  if (v == nullptr) return fallback;
  if (!v->is_boolean()) throw BadRequest{std::string("option \"") + key + "\" must be true or false"};
  return v->get<bool>();
}

std::optional<int> OptionReader::integer(const char* key) {
  const json* v = find(key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_number_integer()) throw BadRequest{std::string("option \"") + key + "\" must be an integer"};
  return v->get<int>();
}

std::optional<double> OptionReader::number(const char* key) {
  const json* v = find(key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_number()) throw BadRequest{std::string("option \"") + key + "\" must be a number"};
  return v->get<double>();
}

std::string OptionReader::selector(const char* key, std::string fallback) {
  const json* v = find(key);
  if (v == nullptr) return fallback;
  return selector_value(*v, std::string("option \"") + key + "\"");
}

std::string OptionReader::selector_value(const json& v, const std::string& what) {
  if (v.is_number_unsigned()) return std::to_string(v.get<unsigned long long>());
  if (v.is_string()) return v.get<std::string>();
  throw BadRequest{what + " must be a feature index (a non-negative integer) or a \"KEY=VALUE\" string"};
}

void OptionReader::finish() const {
  for (const auto& [key, value] : options_.items())
    if (used_.count(key) == 0) throw BadRequest{"unknown option \"" + key + "\""};
}

const json* OptionReader::find(const char* key) {
  used_.insert(key);
  auto it = options_.find(key);
  return it == options_.end() || it->is_null() ? nullptr : &*it;
}

std::vector<NamedText> read_inputs(const json& request, std::size_t fewest, std::size_t most, bool allow_feature) {
  auto it = request.find("inputs");
  if (it == request.end() || !it->is_array()) throw BadRequest{"\"inputs\" must be an array of {\"name\", \"text\"}"};
  if (it->size() < fewest || it->size() > most) {
    const std::string count = fewest == most ? std::to_string(fewest)
                              : most == SIZE_MAX ? "at least " + std::to_string(fewest)
                                                 : std::to_string(fewest) + " or " + std::to_string(most);
    throw BadRequest{"expected " + count + " inputs, got " + std::to_string(it->size())};
  }
  std::vector<NamedText> texts;
  for (const json& input : *it) {
    if (!input.is_object() || !input.contains("name") || !input.contains("text") || !input["name"].is_string() ||
        !input["text"].is_string())
      throw BadRequest{std::string("each input must be {\"name\": string, \"text\": string}") +
                       (allow_feature ? " (and optionally \"feature\")" : "")};
    for (const auto& [key, value] : input.items())
      if (key != "name" && key != "text" && (key != "feature" || !allow_feature))
        throw BadRequest{"unknown input key \"" + key + "\""};
    std::string feature;
    if (auto f = input.find("feature"); f != input.end() && !f->is_null())
      feature = OptionReader::selector_value(*f, "an input's \"feature\"");
    texts.push_back({input["name"].get<std::string>(), input["text"].get<std::string>(), std::move(feature)});
  }
  return texts;
}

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

Result<SumOptions> read_sum_options(OptionReader& o, bool with_direction) {
  MethodOptions m;
  m.method = o.text("method", "auto");
  m.decomposition = o.text("decomposition");
  m.decomposition_p = o.text("decomposition-p");
  m.decomposition_q = o.text("decomposition-q");
  if (with_direction) m.direction = o.text("direction");
  m.union_method = o.text("union");
  if (!parse_sum_method(m.method)) return usage_error("unknown method '" + m.method + "' (" + sum_method_names() + ")");
  if (!m.union_method.empty() && !parse_union_method(m.union_method))
    return usage_error("unknown union '" + m.union_method + "' (" + union_method_names() + ")");
  if (!m.decomposition.empty() && (!m.decomposition_p.empty() || !m.decomposition_q.empty()))
    return usage_error("decomposition excludes decomposition-p and decomposition-q");
  return to_sum_options(m);
}

ApiResponse run_request(const std::string& body, const ApiLimits& limits, const std::function<ApiResponse(const json&)>& handle) {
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
    auto out = body_of(std::string("internal error (a bug in msum): ") + e.what());
    out["exit_code"] = kExitInternal;
    return {500, out.dump() + "\n"};
  }
}

}  // namespace msum::cli::api

namespace msum::cli {

ApiResponse api_error(int status, const std::string& message) {
  nlohmann::ordered_json body = nlohmann::ordered_json::object();
  body["error"] = message;
  return {status, body.dump() + "\n"};
}

}  // namespace msum::cli
