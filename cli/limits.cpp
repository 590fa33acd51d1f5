// SPDX-License-Identifier: Apache-2.0
// --timeout and --max-memory: a library Budget around the whole command, and exit status 5.
#include "limits.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>
#include <optional>
#include <string>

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
  command.add_flag("--quiet", o.quiet, "No progress line on stderr for work that runs past a second");
}

namespace {

// Progress is shown on a terminal, or everywhere with MSUM_PROGRESS=always (tests).
bool wants_progress(const LimitOptions& o) {
  if (o.quiet) return false;
  const char* env = std::getenv("MSUM_PROGRESS");
  if (env != nullptr && std::strcmp(env, "always") == 0) return true;
  if (env != nullptr && std::strcmp(env, "never") == 0) return false;
  return isatty(STDERR_FILENO) == 1;
}

// "msum: 2.4 s  computing P + Q: taking the union (merge 3 of 9) [#######.............]",
// shortened to fit 100 columns, overwriting the previous line.
bool progress_shown = false;  // a progress line is on stderr (the CLI runs one command per process)

void show_progress(const Budget& b) {
  constexpr std::size_t kWidth = 100, kBar = 20;
  char time[32];
  std::snprintf(time, sizeof time, "msum: %.1f s  ", b.elapsed_seconds());
  std::string line = std::string(time) + b.where();
  std::string bar;
  if (const double f = b.fraction(); f >= 0) {
    const std::size_t filled = static_cast<std::size_t>(f * kBar);
    bar = " [" + std::string(filled, '#') + std::string(kBar - filled, '.') + "]";
  }
  if (line.size() + bar.size() > kWidth) line = line.substr(0, kWidth - bar.size() - 3) + "...";
  line = "\r\x1b[K" + line + bar;
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  progress_shown = true;
}

void clear_progress_line() {
  if (!progress_shown) return;
  std::fputs("\r\x1b[K", stderr);
  progress_shown = false;
}

// std::cerr's buffer while progress may show: anything written erases the progress line first,
// so notes, summaries and errors start on a clean line.
class ClearingBuf : public std::streambuf {
 public:
  explicit ClearingBuf(std::streambuf* target) : target_(target) {}

 protected:
  int overflow(int c) override {
    clear_progress_line();
    return c == traits_type::eof() ? traits_type::not_eof(c) : target_->sputc(static_cast<char>(c));
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    clear_progress_line();
    return target_->sputn(s, n);
  }
  int sync() override { return target_->pubsync(); }

 private:
  std::streambuf* target_;
};

struct CerrClearing {
  explicit CerrClearing(bool on) : buf(std::cerr.rdbuf()) {
    if (on) previous = std::cerr.rdbuf(&buf);
  }
  ~CerrClearing() {
    if (previous) std::cerr.rdbuf(previous);
  }
  ClearingBuf buf;
  std::streambuf* previous = nullptr;
};

}  // namespace

int run_with_limits(const LimitOptions& o, const std::function<int()>& command) {
  Limits limits;
  if (o.timeout_option != nullptr && o.timeout_option->count() > 0) {
    // Rounded up to a whole nanosecond: a limit never ends sooner than asked.
    limits.timeout = std::chrono::nanoseconds(static_cast<std::int64_t>(std::ceil(o.timeout_seconds * 1e9)));
  }
  if (o.memory_option != nullptr && o.memory_option->count() > 0) {
    limits.max_memory_bytes = static_cast<std::size_t>(std::ceil(o.max_memory_mb * 1024.0 * 1024.0));
  }
  if (wants_progress(o)) {
    limits.progress = show_progress;
    // MSUM_PROGRESS_AFTER=SECONDS moves the first report (tests use 0).
    if (const char* after = std::getenv("MSUM_PROGRESS_AFTER")) {
      limits.progress_after = std::chrono::milliseconds(static_cast<std::int64_t>(std::atof(after) * 1000));
    }
  }
  const CerrClearing clearing(static_cast<bool>(limits.progress));
  std::optional<Budget> budget;
  if (limits.timeout || limits.max_memory_bytes || limits.progress) budget.emplace(limits);
  const BudgetScope scope(budget ? &*budget : nullptr);
  try {
    const int status = command();
    clear_progress_line();
    return status;
  } catch (const LimitExceeded& e) {
    return report(e.error());
  } catch (const std::bad_alloc&) {
    // GMP aborts on its own allocation failures; this catches those of the standard containers.
    std::string where = budget ? budget->unwound_at() : std::string();
    return report(kExitLimit, "out of memory" + (where.empty() ? std::string() : " while " + where));
  }
}

std::optional<Limits> limits_for_workers() {
  Budget* budget = active_budget();
  if (budget == nullptr) return std::nullopt;
  Limits limits = budget->limits();
  limits.progress = nullptr;
  limits.started = budget->started();  // the command's deadline, limit and elapsed time
  return limits;
}

}  // namespace msum::cli
