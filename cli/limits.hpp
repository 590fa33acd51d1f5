// SPDX-License-Identifier: Apache-2.0
// --timeout, --max-memory and --quiet: every command runs under one library Budget
// (msum/budget.hpp), which also drives the progress line on stderr.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>

#include "msum/budget.hpp"

namespace msum::cli {

struct LimitOptions {
  double timeout_seconds = 0;  ///< > 0 when given
  double max_memory_mb = 0;    ///< > 0 when given; 1 MB = 2^20 bytes
  CLI::Option* timeout_option = nullptr;
  CLI::Option* memory_option = nullptr;
  bool quiet = false;  ///< --quiet: no progress line
};

/// --timeout SECONDS, --max-memory MB and --quiet.
void add_limit_options(CLI::App& command, LimitOptions& options);

/// Runs `command` under a Budget with the limits given (its clock starts here, so reading and
/// writing count), installed for this thread. A limit reached exits 5 with the library's message
/// ("msum: time limit of 0.001 s reached (0.0042 s elapsed) while reading a.dat"); so does
/// std::bad_alloc, with the stage it unwound from. Work that runs past a second shows a progress
/// line on stderr (elapsed time, the stage chain, a bar where the stage knows its total) when
/// stderr is a terminal or MSUM_PROGRESS=always, unless --quiet; the line is cleared at the end.
int run_with_limits(const LimitOptions& options, const std::function<int()>& command);

/// The limits of this thread's active Budget for worker threads (each runs its own Budget): the
/// same clock start and timeout (one deadline, and a limit reached names the limit given), no
/// progress callback. None without an active Budget.
std::optional<Limits> limits_for_workers();

}  // namespace msum::cli
