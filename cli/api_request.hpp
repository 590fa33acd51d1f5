// SPDX-License-Identifier: Apache-2.0
// What every JSON API request shares (msum serve and msum batch): the request's inputs and options
// read strictly, errors as the CLI reports them, and the run under a Budget.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "exit_codes.hpp"
#include "inputs.hpp"
#include "method_options.hpp"
#include "msum/io.hpp"
#include "serve_api.hpp"

namespace msum::cli::api {

using nlohmann::json;

/// A request that is not what the API reads (HTTP 400).
struct BadRequest {
  std::string message;
};

/// {"error", "exit_code", "code", and "file", "polygon", "ring", "vertex" where known} with the
/// status of the CLI's exit code: 503 for a limit, 500 for a bug, 422 otherwise.
ApiResponse error_response(const Error& e);

/// The "options" object of a request; every key must be read (finish() refuses the others).
class OptionReader {
 public:
  explicit OptionReader(const json& request);
  std::string text(const char* key, std::string fallback = {});
  bool flag(const char* key, bool fallback = false);
  std::optional<int> integer(const char* key);
  std::optional<double> number(const char* key);
  /// A feature selector: "N", "KEY=VALUE" or a non-negative integer (as --feature takes them).
  std::string selector(const char* key, std::string fallback = {});
  static std::string selector_value(const json& v, const std::string& what);
  void finish() const;

 private:
  const json* find(const char* key);
  json options_ = json::object();
  std::set<std::string, std::less<>> used_;
};

/// "inputs": between `fewest` and `most` {"name", "text"} objects ("feature" too when
/// `allow_feature`).
std::vector<NamedText> read_inputs(const json& request, std::size_t fewest, std::size_t most, bool allow_feature = true);
/// "scale", "snap", "feature" and "path", as --scale, --snap, --feature and --path.
Result<InputOptions> read_input_options(OptionReader& o);
/// "method", "decomposition", "decomposition-p", "decomposition-q", "direction" (unless
/// `with_direction` is false: separate's "direction" is its own) and "union", checked as the CLI
/// checks them, as SumOptions.
Result<SumOptions> read_sum_options(OptionReader& o, bool with_direction = true);

/// Parses `body`, then runs `handle` under a Budget with the request's limits; every failure
/// becomes its response (400 malformed, 422 invalid input, 503 limit, 500 bug).
ApiResponse run_request(const std::string& body, const ApiLimits& limits, const std::function<ApiResponse(const json&)>& handle);

/// The operations, by name: the routes POST /api/NAME and msum batch's "op".
struct Operation {
  std::string_view name;
  ApiResponse (*handle)(const json& request);
};
const std::vector<Operation>& operations();

ApiResponse sum_request(const json& request);        ///< serve_api.cpp
ApiResponse decompose_request(const json& request);  ///< serve_api.cpp
ApiResponse boolean_request(const json& request);    ///< serve_api.cpp
ApiResponse cspace_request(const json& request);     ///< api_apps.cpp
ApiResponse plan_request(const json& request);       ///< api_apps.cpp
ApiResponse contain_request(const json& request);    ///< api_apps.cpp
ApiResponse separate_request(const json& request);   ///< api_apps.cpp
ApiResponse nfp_request(const json& request);        ///< api_apps.cpp

}  // namespace msum::cli::api
