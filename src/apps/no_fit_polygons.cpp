// SPDX-License-Identifier: Apache-2.0
// No-fit and inner-fit polygons of a nesting instance: every ordered pair of oriented items, summed
// in parallel, each distinct pair of shapes once.
//
// NFP(a, b) = A + -(B - b0) for the shapes A, B in their orientations and B's reference point b0.
// Two pairs with equal shapes have equal NFPs (the cache), and NFP(b, a) = -NFP(a, b) + a0 + b0
// (B + -(A - a0) = -(A + -B) + a0), so about half the pairs are derived, not summed. Sums run on
// worker threads over a shared job counter; results land in their pair's slot, so the output is
// the same for any number of threads.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "msum/nesting.hpp"

namespace msum {

namespace {

struct RingLess {
  bool operator()(const RatRing& a, const RatRing& b) const {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), RatPointLess{});
  }
};
using ShapePair = std::pair<RatRing, RatRing>;
struct PairLess {
  bool operator()(const ShapePair& a, const ShapePair& b) const {
    RingLess less;
    if (less(a.first, b.first)) return true;
    if (less(b.first, a.first)) return false;
    return less(a.second, b.second);
  }
};

RatRing minus(const RatRing& ring, const RatPoint& offset) {
  RatRing out;
  out.reserve(ring.size());
  for (const RatPoint& v : ring) out.push_back(v - offset);
  return out;
}

// -T + offset, sorted again (segment ends swap their order under negation).
TightSet mirrored_tight(const TightSet& t, const RatPoint& offset) {
  TightSet out;
  for (const RatPoint& p : t.points) out.points.push_back(offset - p);
  for (const auto& [a, b] : t.segments) out.segments.emplace_back(offset - b, offset - a);
  std::sort(out.points.begin(), out.points.end(), RatPointLess{});
  std::sort(out.segments.begin(), out.segments.end(), [](const auto& x, const auto& y) {
    if (x.first != y.first) return RatPointLess{}(x.first, y.first);
    return RatPointLess{}(x.second, y.second);
  });
  return out;
}

struct Extent {
  mpq_class lo_x, lo_y, hi_x, hi_y;
};

Extent extent_of(const RatRing& ring) {
  Extent e{ring[0].x(), ring[0].y(), ring[0].x(), ring[0].y()};
  for (const RatPoint& v : ring) {
    const mpq_class x = v.x(), y = v.y();
    if (x < e.lo_x) e.lo_x = x;
    if (x > e.hi_x) e.hi_x = x;
    if (y < e.lo_y) e.lo_y = y;
    if (y > e.hi_y) e.hi_y = y;
  }
  return e;
}

// The placements of B's reference point with B in [0, length] x [0, height]: [x0, x1] x [y0, y1].
InnerFit inner_fit(std::size_t oriented, const RatRing& shape, const mpq_class& length, const mpq_class& height) {
  InnerFit out;
  out.oriented = oriented;
  const Extent e = extent_of(shape);
  const RatPoint& b0 = shape[0];
  const mpq_class x0 = b0.x() - e.lo_x, x1 = length - (e.hi_x - b0.x());
  const mpq_class y0 = b0.y() - e.lo_y, y1 = height - (e.hi_y - b0.y());
  if (x1 < x0 || y1 < y0) return out;
  const RatPoint lo(x0, y0), hi(x1, y1);
  if (x0 < x1 && y0 < y1) {
    out.polygons.push_back({{lo, RatPoint(x1, y0), hi, RatPoint(x0, y1)}, {}});
  } else if (x0 == x1 && y0 == y1) {
    out.tight.points.push_back(lo);
  } else {
    out.tight.segments.emplace_back(lo, hi);
  }
  return out;
}

struct Job {
  RatRing a, b;  // b translated so that its reference point is the origin
  SumResult result;
};

// Sums every job on `threads` workers; the first error or exception stops the rest and is
// returned or rethrown.
std::optional<Error> run_jobs(std::vector<Job>& jobs, const NfpOptions& options) {
  unsigned threads = options.threads != 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(jobs.size(), 1)));
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished;
  std::optional<Error> error;
  std::exception_ptr thrown;
  auto worker = [&] {
    std::optional<Budget> budget;
    if (options.limits != nullptr) budget.emplace(*options.limits);
    SumOptions sum = options.sum;
    sum.tight_set = true;
    sum.budget = budget ? &*budget : nullptr;
    for (std::size_t j; !stop && (j = next++) < jobs.size();) {
      try {
        auto r = minkowski_sum(RatPolygonSet{{jobs[j].a, {}}}, negated(RatPolygonSet{{jobs[j].b, {}}}), sum);
        if (!r) {
          std::lock_guard lock(mutex);
          if (!error) error = r.error();
          stop = true;
        } else {
          jobs[j].result = std::move(r).value();
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!thrown) thrown = std::current_exception();
        stop = true;
      }
      // Only the last job, or a stop, wakes the caller (it also wakes every 200 ms for progress):
      // a wake-up per job costs more than a small sum.
      if (++done == jobs.size() || stop) {
        const std::lock_guard lock(mutex);
        finished.notify_all();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  // The progress callback may throw (a limit checked on this thread): stop the workers, join them,
  // then rethrow.
  std::exception_ptr reporting;
  try {
    if (options.progress) options.progress(0, jobs.size());
    std::unique_lock lock(mutex);
    while (done < jobs.size() && !stop) {
      finished.wait_for(lock, std::chrono::milliseconds(200));
      if (options.progress) {
        lock.unlock();
        options.progress(done, jobs.size());
        lock.lock();
      }
    }
  } catch (...) {
    reporting = std::current_exception();
    stop = true;
  }
  for (std::thread& t : pool) t.join();
  if (reporting) std::rethrow_exception(reporting);
  if (thrown) std::rethrow_exception(thrown);
  return error;
}

}  // namespace

Result<NfpSet> no_fit_polygons(const NestingInstance& instance, const NfpOptions& options) {
  NfpSet out;
  mpq_class length = 0;
  for (std::size_t i = 0; i < instance.items.size(); ++i) {
    const NestingItem& item = instance.items[i];
    mpq_class widest = 0;
    for (std::size_t o = 0; o < item.orientations.size(); ++o) {
      OrientedItem oi;
      oi.item = i;
      oi.orientation = o;
      oi.rotation = rational_rotation(item.orientations[o], options.tolerance_degrees);
      oi.shape = rotated(item.shape, oi.rotation);
      const Extent e = extent_of(oi.shape);
      if (e.hi_x - e.lo_x > widest) widest = e.hi_x - e.lo_x;
      out.oriented.push_back(std::move(oi));
    }
    length += widest * item.demand;
  }
  out.strip_length = options.strip_length.value_or(length);

  // Which pairs are summed: the first pair of each distinct (A, B - b0); the others copy it, or
  // mirror the job of (B, A - a0).
  struct Source {
    std::size_t job = 0;
    bool mirrored = false;
    RatPoint offset;  // a0 + b0 when mirrored
  };
  std::vector<Job> jobs;
  std::vector<Source> sources;
  std::map<ShapePair, std::size_t, PairLess> cache;
  const std::size_t n = out.oriented.size();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      const RatRing& sa = out.oriented[a].shape;
      const RatRing& sb = out.oriented[b].shape;
      ShapePair key{sa, minus(sb, sb[0])};
      if (auto hit = cache.find(key); hit != cache.end()) {
        sources.push_back({hit->second, false, RatPoint()});
        ++out.from_cache;
        continue;
      }
      if (auto hit = cache.find(ShapePair{sb, minus(sa, sa[0])}); hit != cache.end()) {
        sources.push_back({hit->second, true, sa[0] + sb[0]});
        ++out.from_cache;
        continue;
      }
      cache.emplace(key, jobs.size());
      sources.push_back({jobs.size(), false, RatPoint()});
      jobs.push_back({key.first, key.second, {}});
    }
  }
  if (auto e = run_jobs(jobs, options)) return *e;
  out.sums = jobs.size();

  out.nfps.reserve(n * n);
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const Source& s = sources[k];
    const SumResult& r = jobs[s.job].result;
    NoFitPolygon nfp;
    nfp.a = k / n;
    nfp.b = k % n;
    if (s.mirrored) {
      nfp.polygons = translated(negated(r.polygons), s.offset);
      nfp.tight = mirrored_tight(r.tight, s.offset);
    } else {
      nfp.polygons = r.polygons;
      nfp.tight = r.tight;
    }
    out.nfps.push_back(std::move(nfp));
  }
  if (instance.strip_height) {
    for (std::size_t o = 0; o < n; ++o) {
      out.ifps.push_back(inner_fit(o, out.oriented[o].shape, out.strip_length, *instance.strip_height));
    }
  }
  return out;
}

}  // namespace msum
