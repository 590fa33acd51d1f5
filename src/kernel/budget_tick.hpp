// SPDX-License-Identifier: Apache-2.0
// The library's check point for the active Budget (budget.hpp): one thread-local load and a
// branch when no budget is active, a decrement when one is, a clock read every 1024th time.
#pragma once

#include "msum/budget.hpp"

namespace msum::detail {

/// This thread's active budget; constant-initialised, so reads need no TLS wrapper call.
extern constinit thread_local Budget* t_active_budget;

struct BudgetAccess {
  static void tick(Budget& b) {
    if (--b.countdown_ == 0) b.on_countdown();
  }
};

/// A check point: call it in every loop whose trip count the input can make large. Throws
/// LimitExceeded when a limit of the active budget is reached.
inline void budget_tick() {
  if (Budget* b = t_active_budget) [[unlikely]]
    BudgetAccess::tick(*b);
}

}  // namespace msum::detail
