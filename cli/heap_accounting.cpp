// SPDX-License-Identifier: Apache-2.0
// Replaces the global operator new and delete (and GMP's allocator, once enabled) with malloc and
// free plus a per-thread count of malloc_usable_size bytes. A block freed on another thread than
// the one that allocated it moves bytes between the two counts; msum's computations run on one
// thread each, so a request's count is its own.
#include "heap_accounting.hpp"

#include <gmp.h>
#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

namespace msum::cli {

namespace {

std::atomic<bool> enabled{false};
thread_local long long live_bytes = 0;  // trivially initialised: safe in any allocation, at any time
thread_local long long baseline_bytes = 0;
thread_local long long peak_bytes = 0;  // the most live_bytes has been since the innermost baseline

void note_peak() {
  if (live_bytes > peak_bytes) peak_bytes = live_bytes;
}

void count_in(void* p) {
  if (p != nullptr && enabled.load(std::memory_order_relaxed)) {
    live_bytes += static_cast<long long>(malloc_usable_size(p));
    note_peak();
  }
}

void count_out(void* p) {
  if (p != nullptr && enabled.load(std::memory_order_relaxed))
    live_bytes -= static_cast<long long>(malloc_usable_size(p));
}

void* allocate(std::size_t n, std::size_t alignment) {
  if (n == 0) n = 1;
  for (;;) {
    void* p = nullptr;
    if (alignment <= alignof(std::max_align_t)) {
      p = std::malloc(n);
    } else if (posix_memalign(&p, alignment, n) != 0) {
      p = nullptr;
    }
    if (p != nullptr) {
      count_in(p);
      return p;
    }
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) return nullptr;
    handler();
  }
}

void release(void* p) {
  count_out(p);
  std::free(p);
}

void* checked(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void* gmp_allocate(std::size_t n) {
  void* p = std::malloc(n);
  if (p == nullptr) std::abort();  // GMP's own allocator aborts too
  count_in(p);
  return p;
}

void* gmp_reallocate(void* old, std::size_t, std::size_t n) {
  const long long before = old != nullptr ? static_cast<long long>(malloc_usable_size(old)) : 0;
  void* p = std::realloc(old, n);
  if (p == nullptr) std::abort();
  if (enabled.load(std::memory_order_relaxed)) {
    live_bytes += static_cast<long long>(malloc_usable_size(p)) - before;
    note_peak();
  }
  return p;
}

void gmp_free(void* p, std::size_t) { release(p); }

}  // namespace

void enable_heap_accounting() {
  mp_set_memory_functions(gmp_allocate, gmp_reallocate, gmp_free);
  enabled.store(true, std::memory_order_relaxed);
}

std::size_t thread_heap_bytes() {
  const long long n = live_bytes - baseline_bytes;
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

std::size_t thread_heap_peak() {
  const long long n = peak_bytes - baseline_bytes;
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

HeapBaseline::HeapBaseline() : previous_(baseline_bytes), previous_peak_(peak_bytes) {
  baseline_bytes = live_bytes;
  peak_bytes = live_bytes;
}
HeapBaseline::~HeapBaseline() {
  baseline_bytes = previous_;
  peak_bytes = std::max(peak_bytes, previous_peak_);
}

}  // namespace msum::cli

// The replaceable global allocation functions ([new.delete]); every form goes through allocate / release.
void* operator new(std::size_t n) { return msum::cli::checked(msum::cli::allocate(n, 0)); }
void* operator new[](std::size_t n) { return msum::cli::checked(msum::cli::allocate(n, 0)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return msum::cli::allocate(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return msum::cli::allocate(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  return msum::cli::checked(msum::cli::allocate(n, static_cast<std::size_t>(a)));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return msum::cli::checked(msum::cli::allocate(n, static_cast<std::size_t>(a)));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return msum::cli::allocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return msum::cli::allocate(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { msum::cli::release(p); }
void operator delete[](void* p) noexcept { msum::cli::release(p); }
void operator delete(void* p, std::size_t) noexcept { msum::cli::release(p); }
void operator delete[](void* p, std::size_t) noexcept { msum::cli::release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { msum::cli::release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { msum::cli::release(p); }
void operator delete(void* p, std::align_val_t) noexcept { msum::cli::release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { msum::cli::release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { msum::cli::release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { msum::cli::release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { msum::cli::release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { msum::cli::release(p); }
