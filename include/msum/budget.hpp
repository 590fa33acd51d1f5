// SPDX-License-Identifier: Apache-2.0
// Time and memory limits for library calls: a caller-owned Budget, checked cooperatively.
//
// No global state: a Budget belongs to whoever sets the limits; a BudgetScope makes it the one
// this thread's library calls check (as CounterScope does for KernelCounters), and the options
// of minkowski_sum, boolean_operation and decompose take one too. The library checks it at cheap
// points of its loops (every predicate and construction of the kernel, every step of the
// decomposition dynamic programs, every convex sum, every merge of a union): the clock every
// kTicksPerClockCheck such points and the memory figure every kTicksPerProbe, and both at every
// Stage. A limit reached throws LimitExceeded, an InputError with ErrorCode::ResourceLimit whose
// message says which limit and where the work was. docs/design/limits.md has the details.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "msum/error.hpp"

namespace msum {

/// The process's resident set size in bytes (Linux: /proc/self/statm; elsewhere the peak
/// resident size from getrusage), or 0 when the system does not say. Thread-safe.
std::size_t process_resident_bytes();

/// The memory figure a Budget compares with its limit; process_resident_bytes by default.
using MemoryProbe = std::size_t (*)();

class Budget;

struct Limits {
  /// Wall time allowed from the Budget's start; zero or negative: already over.
  std::optional<std::chrono::nanoseconds> timeout;
  /// When the Budget's clock starts; unset: at its construction. Worker threads pass their
  /// command's start, so that they share its deadline and report its limit and elapsed time.
  std::optional<std::chrono::steady_clock::time_point> started;
  /// Largest memory figure allowed, in bytes.
  std::optional<std::size_t> max_memory_bytes;
  MemoryProbe memory_probe = &process_resident_bytes;
  /// Progress (not a limit): called on the working thread at check points once `progress_after`
  /// has passed since the Budget's construction, then at most every `progress_every`, and at every
  /// new Stage after that; null: never. It must not throw. Budget::where() and
  /// Budget::fraction() say where the work is.
  std::function<void(const Budget&)> progress;
  std::chrono::milliseconds progress_after{1000}, progress_every{200};
};

enum class LimitKind { Time, Memory };
/// "time", "memory".
std::string_view to_string(LimitKind kind);

/// A limit of a Budget was reached. what() is the whole message, e.g. "time limit of 0.001 s
/// reached (0.0043 s elapsed) while summing convex pairs (pair 17 of 400)".
class LimitExceeded : public InputError {
 public:
  LimitExceeded(LimitKind kind, std::string stage, Error error)
      : InputError(std::move(error)), kind_(kind), stage_(std::move(stage)) {}
  LimitKind kind() const { return kind_; }
  /// Where the work was: the Stage chain, outermost first ("" outside every Stage).
  const std::string& stage() const { return stage_; }

 private:
  LimitKind kind_;
  std::string stage_;
};

class Stage;
namespace detail {
struct BudgetAccess;
}

/// Limits for the work of one thread. Not copyable; one thread at a time may check it.
class Budget {
 public:
  using Clock = std::chrono::steady_clock;
  /// Check points between two reads of the clock, and between two memory probes.
  static constexpr std::uint32_t kTicksPerClockCheck = 1024;
  static constexpr std::uint32_t kTicksPerProbe = 64 * kTicksPerClockCheck;

  /// The clock starts now.
  explicit Budget(const Limits& limits = {});
  Budget(const Budget&) = delete;
  Budget& operator=(const Budget&) = delete;

  const Limits& limits() const { return limits_; }
  /// Checks both limits now, the memory probe included; throws LimitExceeded.
  void check();
  /// Seconds since the clock started (Limits::started, else construction).
  double elapsed_seconds() const;
  Clock::time_point started() const { return start_; }
  /// The largest memory figure the probe has returned so far (0 before the first probe).
  std::size_t memory_seen() const { return memory_seen_; }
  /// The current Stage chain, outermost first, joined by ": " ("" outside every Stage).
  std::string where() const;
  /// How far the innermost Stage that knows its total is (k / n, in [0, 1]); -1 when none does.
  double fraction() const;
  /// Where the work was when an exception (std::bad_alloc, say) last unwound out of a Stage of
  /// this budget: the chain as where() said it then ("" if none did).
  const std::string& unwound_at() const { return unwound_at_; }

 private:
  friend class Stage;
  friend struct detail::BudgetAccess;
  void on_countdown();  // the slow part of a check point
  void check_time() const;
  void check_memory();
  void maybe_progress();
  [[noreturn]] void exceeded(LimitKind kind, const std::string& measure) const;

  Limits limits_;
  Clock::time_point start_;
  std::optional<Clock::time_point> deadline_;
  Clock::time_point next_progress_;
  std::uint32_t countdown_ = 1;        // check points left until the next clock read
  std::uint32_t probe_countdown_ = 1;  // clock reads left until the next memory probe
  std::size_t memory_seen_ = 0;
  const Stage* stage_ = nullptr;  // innermost open Stage
  std::string unwound_at_;
};

/// Makes `budget` the one this thread's library calls check, until the scope ends (scopes nest;
/// the previous one is restored). A null budget leaves the current one in place, so a call
/// without a budget inside a budgeted computation still honours the outer limits.
class BudgetScope {
 public:
  explicit BudgetScope(Budget* budget);
  ~BudgetScope();
  BudgetScope(const BudgetScope&) = delete;
  BudgetScope& operator=(const BudgetScope&) = delete;

 private:
  Budget* previous_;
};

/// This thread's active budget, or null.
Budget* active_budget();

/// Names the work in progress for the messages of this thread's active budget, and checks it
/// (both limits); without an active budget it does nothing. Stages nest: "summing: union
/// (divide-conquer): merge 3 of 7". The name is copied only when a budget is active.
class Stage {
 public:
  explicit Stage(std::string_view name, std::string_view unit = {});
  ~Stage();
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;
  /// Progress: item k (1-based) of n (the unit given at construction: "pair 3 of 400"; n = 0
  /// when the total is not known: "merge 3"); also one check point.
  void at(std::size_t k, std::size_t n);
  /// "name (unit k of n)", "name (unit k)" or "name".
  std::string describe() const;

 private:
  friend class Budget;
  Budget* budget_;
  const Stage* parent_ = nullptr;
  std::string name_, unit_;
  std::size_t k_ = 0, n_ = 0;
  int uncaught_ = 0;
};

}  // namespace msum
