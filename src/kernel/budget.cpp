// SPDX-License-Identifier: Apache-2.0
// Budget, BudgetScope and Stage: limits on time and memory checked at the library's check points.
#include "msum/budget.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>

#include "kernel/budget_tick.hpp"

namespace msum {

namespace detail {
constinit thread_local Budget* t_active_budget = nullptr;
}  // namespace detail

std::size_t process_resident_bytes() {
#ifdef __linux__
  // statm: size resident shared text lib data dt, in pages. open/read, not iostreams: this runs
  // every kTicksPerProbe check points and should cost a few microseconds.
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    char buf[128];
    const ssize_t n = ::read(fd, buf, sizeof buf - 1);
    ::close(fd);
    if (n > 0) {
      buf[n] = '\0';
      unsigned long long size = 0, resident = 0;
      if (std::sscanf(buf, "%llu %llu", &size, &resident) == 2) {
        const long page = ::sysconf(_SC_PAGESIZE);
        return static_cast<std::size_t>(resident) * static_cast<std::size_t>(page > 0 ? page : 4096);
      }
    }
  }
#endif
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0;
#ifdef __APPLE__
  return static_cast<std::size_t>(usage.ru_maxrss);  // bytes there
#else
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // kilobytes
#endif
}

std::string_view to_string(LimitKind kind) { return kind == LimitKind::Time ? "time" : "memory"; }

namespace {

std::string format_number(double v, const char* spec) {
  char buf[64];
  std::snprintf(buf, sizeof buf, spec, v);
  return buf;
}

std::string megabytes(std::size_t bytes) {
  return format_number(static_cast<double>(bytes) / (1024.0 * 1024.0), "%.4g") + " MB";
}

}  // namespace

Budget::Budget(const Limits& limits) : limits_(limits), start_(limits.started.value_or(Clock::now())) {
  if (limits_.timeout) deadline_ = start_ + *limits_.timeout;
  next_progress_ = start_ + limits_.progress_after;
}

void Budget::maybe_progress() {
  if (!limits_.progress) return;
  const Clock::time_point now = Clock::now();
  if (now < next_progress_) return;
  next_progress_ = now + limits_.progress_every;
  limits_.progress(*this);
}

double Budget::fraction() const {
  for (const Stage* s = stage_; s; s = s->parent_) {
    if (s->n_ > 0) return std::min(1.0, static_cast<double>(s->k_) / static_cast<double>(s->n_));
  }
  return -1;
}

double Budget::elapsed_seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

std::string Budget::where() const {
  std::string out;
  // The chain runs innermost to outermost; the message reads outermost first.
  for (const Stage* s = stage_; s; s = s->parent_) out = out.empty() ? s->describe() : s->describe() + ": " + out;
  return out;
}

void Budget::exceeded(LimitKind kind, const std::string& measure) const {
  const std::string stage = where();
  Error e;
  e.code = ErrorCode::ResourceLimit;
  if (kind == LimitKind::Time) {
    const double limit = std::chrono::duration<double>(*limits_.timeout).count();
    e.message = "time limit of " + format_number(limit, "%g") + " s reached (" + measure + ")";
  } else {
    e.message = "memory limit of " + megabytes(*limits_.max_memory_bytes) + " reached (" + measure + ")";
  }
  if (!stage.empty()) e.message += " while " + stage;
  throw LimitExceeded(kind, stage, std::move(e));
}

void Budget::check_time() const {
  if (!deadline_) return;
  const Clock::time_point now = Clock::now();
  if (now >= *deadline_) {
    exceeded(LimitKind::Time, format_number(std::chrono::duration<double>(now - start_).count(), "%.3g") + " s elapsed");
  }
}

void Budget::check_memory() {
  if (!limits_.max_memory_bytes || !limits_.memory_probe) return;
  const std::size_t used = limits_.memory_probe();
  if (used > memory_seen_) memory_seen_ = used;
  if (used > *limits_.max_memory_bytes) exceeded(LimitKind::Memory, megabytes(used) + " in use");
}

void Budget::check() {
  check_time();
  check_memory();
  maybe_progress();
}

void Budget::on_countdown() {
  countdown_ = kTicksPerClockCheck;
  check_time();
  maybe_progress();
  if (--probe_countdown_ == 0) {
    probe_countdown_ = kTicksPerProbe / kTicksPerClockCheck;
    check_memory();
  }
}

BudgetScope::BudgetScope(Budget* budget) : previous_(detail::t_active_budget) {
  if (budget) detail::t_active_budget = budget;
}

BudgetScope::~BudgetScope() { detail::t_active_budget = previous_; }

Budget* active_budget() { return detail::t_active_budget; }

Stage::Stage(std::string_view name, std::string_view unit) : budget_(detail::t_active_budget) {
  if (!budget_) return;
  name_ = name;
  unit_ = unit;
  parent_ = budget_->stage_;
  uncaught_ = std::uncaught_exceptions();
  budget_->stage_ = this;
  try {
    budget_->check();
  } catch (...) {
    budget_->stage_ = parent_;  // the destructor does not run for a constructor that throws
    throw;
  }
}

Stage::~Stage() {
  if (!budget_) return;
  // Unwinding (std::bad_alloc, a limit): remember the innermost place for the caller's report.
  if (std::uncaught_exceptions() > uncaught_ && budget_->unwound_at_.empty()) {
    try {
      budget_->unwound_at_ = budget_->where();
    } catch (...) {  // out of memory for the message itself: keep the report without a place
    }
  }
  budget_->stage_ = parent_;
}

void Stage::at(std::size_t k, std::size_t n) {
  if (!budget_) return;
  k_ = k;
  n_ = n;
  detail::BudgetAccess::tick(*budget_);
}

std::string Stage::describe() const {
  if (k_ == 0 || unit_.empty()) return name_;
  std::string out = name_ + " (" + unit_ + " " + std::to_string(k_);
  if (n_ > 0) out += " of " + std::to_string(n_);
  return out + ")";
}

}  // namespace msum
