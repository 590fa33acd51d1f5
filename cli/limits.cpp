// SPDX-License-Identifier: Apache-2.0
// --timeout and --max-memory: a library Budget around the whole command, and exit status 5.
#include "limits.hpp"

#include <chrono>
#include <cmath>
#include <new>
#include <optional>

#include "exit_codes.hpp"
#include "msum/budget.hpp"

namespace msum::cli {

void add_limit_options(CLI::App& command, LimitOptions& o) {
  o.timeout_option = command
                         .add_option("--timeout", o.timeout_seconds,
                                     "Stop with exit status 5 once the command has run SECONDS of wall time "
                                     "(reading and writing included; decimals allowed: 0.5)")
                         ->type_name("SECONDS")
                         ->check(CLI::PositiveNumber);
  o.memory_option = command
                        .add_option("--max-memory", o.max_memory_mb,
                                    "Stop with exit status 5 once the process's resident memory exceeds MB "
                                    "megabytes (1 MB = 2^20 bytes; checked while the work runs, see docs/cli.md)")
                        ->type_name("MB")
                        ->check(CLI::PositiveNumber);
}

int run_with_limits(const LimitOptions& o, const std::function<int()>& command) {
  Limits limits;
  if (o.timeout_option != nullptr && o.timeout_option->count() > 0) {
    // Rounded up to a whole nanosecond: a limit never ends sooner than asked.
    limits.timeout = std::chrono::nanoseconds(static_cast<std::int64_t>(std::ceil(o.timeout_seconds * 1e9)));
  }
  if (o.memory_option != nullptr && o.memory_option->count() > 0) {
    limits.max_memory_bytes = static_cast<std::size_t>(std::ceil(o.max_memory_mb * 1024.0 * 1024.0));
  }
  std::optional<Budget> budget;
  if (limits.timeout || limits.max_memory_bytes) budget.emplace(limits);
  const BudgetScope scope(budget ? &*budget : nullptr);
  try {
    return command();
  } catch (const LimitExceeded& e) {
    return report(e.error());
  } catch (const std::bad_alloc&) {
    // GMP aborts on its own allocation failures; this catches those of the standard containers.
    std::string where = budget ? budget->unwound_at() : std::string();
    return report(kExitLimit, "out of memory" + (where.empty() ? std::string() : " while " + where));
  }
}

}  // namespace msum::cli
