// SPDX-License-Identifier: Apache-2.0
// KernelCounters and CounterScope: per-thread predicate counts in a context owned by the caller.
#include "kernel/counting.hpp"

namespace msum {

namespace detail {
constinit thread_local KernelCounters* t_active_counters = nullptr;
}  // namespace detail

KernelCounters& KernelCounters::operator+=(const KernelCounters& o) {
  filtered += o.filtered;
  exact += o.exact;
  constructions += o.constructions;
  return *this;
}

KernelCounters operator-(KernelCounters a, const KernelCounters& b) {
  a.filtered -= b.filtered;
  a.exact -= b.exact;
  a.constructions -= b.constructions;
  return a;
}

CounterScope::CounterScope(KernelCounters* counters)
    : counters_(counters), previous_(detail::t_active_counters), start_(counters ? *counters : KernelCounters{}) {
  detail::t_active_counters = counters;
}

CounterScope::~CounterScope() {
  detail::t_active_counters = previous_;
  if (previous_ && counters_ && previous_ != counters_) *previous_ += *counters_ - start_;
}

KernelCounters* active_counters() { return detail::t_active_counters; }

}  // namespace msum
