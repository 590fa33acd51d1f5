// SPDX-License-Identifier: Apache-2.0
// The JSON API of msum serve, without the HTTP layer: a request body in, a status and body out.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace msum::cli {

struct ApiResponse {
  int status = 200;  ///< HTTP status: 200, 400 (malformed request), 422 (invalid input), 503 (limit), 500
  std::string body;  ///< JSON
};

struct ApiLimits {
  std::optional<std::chrono::nanoseconds> request_timeout{std::chrono::seconds(30)};  ///< none: unbounded
  /// Heap bytes one request may hold (heap_accounting.hpp; enable_heap_accounting() must have run).
  std::optional<std::size_t> max_memory_bytes;
};

/// POST /api/NAME for NAME in sum, decompose, boolean, cspace, plan, contain, separate and nfp:
/// {"inputs": [{"name", "text"}, ...], "options": {...}} (docs/cli.md, "msum serve"). A 200 body
/// is exactly what the CLI prints with --format json for the same inputs and options (with
/// "details": true, sum adds a top-level "details" key; nfp's JSON lines come as one object);
/// errors are {"error": message, "exit_code": the CLI's status, ...}. An unknown NAME is 404.
ApiResponse api_request(std::string_view operation, const std::string& body, const ApiLimits& limits);

/// {"error": message} with `status` (400, 404, 413, ...), for the HTTP layer's own refusals.
ApiResponse api_error(int status, const std::string& message);

}  // namespace msum::cli
