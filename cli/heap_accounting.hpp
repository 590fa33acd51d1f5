// SPDX-License-Identifier: Apache-2.0
// Heap bytes per thread, for msum serve's per-request memory limit (--max-memory): this binary's
// operator new and delete, and GMP's allocations, counted on the thread that makes them.
#pragma once

#include <cstddef>

namespace msum::cli {

/// Turns the counting on, for good (msum serve --max-memory does, before its threads start);
/// until then operator new and delete are malloc and free and count nothing.
void enable_heap_accounting();

/// Heap bytes this thread has allocated and not freed since the innermost live HeapBaseline of
/// the thread was made (0 when it has freed more than it allocated since, or accounting is off).
/// A Budget's MemoryProbe: it is called on the thread doing the work.
std::size_t thread_heap_bytes();

/// The most thread_heap_bytes() has been since the innermost live HeapBaseline of the thread was
/// made: the peak of what a computation run inside it allocated (msum bench --heap).
std::size_t thread_heap_peak();

/// Makes "now" the zero of thread_heap_bytes() and of thread_heap_peak() on this thread while it
/// lives (restores the previous zero after).
class HeapBaseline {
 public:
  HeapBaseline();
  ~HeapBaseline();
  HeapBaseline(const HeapBaseline&) = delete;
  HeapBaseline& operator=(const HeapBaseline&) = delete;

 private:
  long long previous_, previous_peak_;
};

}  // namespace msum::cli
