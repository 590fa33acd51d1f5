// SPDX-License-Identifier: Apache-2.0
// The kernel's hooks into the current thread's KernelCounters (see CounterScope in kernel.hpp);
// each predicate and construction is also a check point of the active Budget (budget.hpp).
#pragma once

#include "kernel/budget_tick.hpp"
#include "msum/kernel.hpp"

namespace msum::detail {

/// The active context of this thread; constant-initialised, so reads need no TLS wrapper call.
extern constinit thread_local KernelCounters* t_active_counters;

inline void count_filtered() {
  if (KernelCounters* c = t_active_counters) ++c->filtered;
  budget_tick();
}
inline void count_exact() {
  if (KernelCounters* c = t_active_counters) ++c->exact;
  budget_tick();
}
inline void count_construction() {
  if (KernelCounters* c = t_active_counters) ++c->constructions;
  budget_tick();
}

}  // namespace msum::detail
