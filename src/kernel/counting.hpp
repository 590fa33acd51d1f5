// SPDX-License-Identifier: Apache-2.0
// The kernel's hooks into the current thread's KernelCounters (see CounterScope in kernel.hpp).
#pragma once

#include "msum/kernel.hpp"

namespace msum::detail {

/// The active context of this thread; constant-initialised, so reads need no TLS wrapper call.
extern constinit thread_local KernelCounters* t_active_counters;

inline void count_filtered() {
  if (KernelCounters* c = t_active_counters) ++c->filtered;
}
inline void count_exact() {
  if (KernelCounters* c = t_active_counters) ++c->exact;
}
inline void count_construction() {
  if (KernelCounters* c = t_active_counters) ++c->constructions;
}

}  // namespace msum::detail
