// SPDX-License-Identifier: Apache-2.0
// The JSON API of msum serve, without the HTTP layer: a request body in, a status and body out.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

namespace msum::cli {

struct ApiResponse {
  int status = 200;  ///< HTTP status: 200, 400 (malformed request), 422 (invalid input), 503 (limit), 500
  std::string body;  ///< JSON
};

struct ApiLimits {
  std::chrono::nanoseconds request_timeout{std::chrono::seconds(30)};
  /// Heap bytes one request may hold (heap_accounting.hpp; enable_heap_accounting() must have run).
  std::optional<std::size_t> max_memory_bytes;
};

/// POST /api/sum, /api/decompose and /api/boolean: {"inputs": [{"name", "text"}, ...],
/// "options": {...}} (docs/cli.md, "msum serve"). A 200 body is exactly what the CLI prints
/// with --format json for the same inputs and options (with "details": true, /api/sum adds a
/// top-level "details" key); errors are {"error": message, "exit_code": the CLI's status, ...}.
ApiResponse api_sum(const std::string& body, const ApiLimits& limits);
ApiResponse api_decompose(const std::string& body, const ApiLimits& limits);
ApiResponse api_boolean(const std::string& body, const ApiLimits& limits);

/// {"error": message} with `status` (400, 404, 413, ...), for the HTTP layer's own refusals.
ApiResponse api_error(int status, const std::string& message);

}  // namespace msum::cli
