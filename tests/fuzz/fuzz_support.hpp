// SPDX-License-Identifier: Apache-2.0
// What every fuzz target shares: a byte reader that decodes small polygons, and the oracle's verdicts.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "msum/error.hpp"
#include "msum/polygon.hpp"

namespace msum::fuzz {

/// A finding: prints it and aborts, so that libFuzzer saves the input and the replay test fails.
[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "msum fuzz: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

#define MSUM_FUZZ_CHECK(cond, what)                                   \
  do {                                                                \
    if (!(cond)) ::msum::fuzz::fail(std::string("check failed: ") + #cond + ": " + (what)); \
  } while (0)

/// Runs `body`; a typed input error (msum::InputError) is an acceptable answer, anything else that
/// escapes (InternalError: a failed MSUM_CHECK; any other exception) is a bug.
template <class F>
int guarded(F&& body) {
  try {
    body();
  } catch (const InputError&) {
  } catch (const InternalError& e) {
    fail(std::string("internal error: ") + e.what());
  } catch (const std::exception& e) {
    fail(std::string("unexpected exception: ") + e.what());
  } catch (...) {
    fail("unexpected exception of unknown type");
  }
  return 0;
}

/// Reads the fuzzer's bytes front to back; past the end every read gives 0, so each input decodes.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : p_(data), end_(data + size) {}
  std::uint8_t u8() { return p_ < end_ ? *p_++ : 0; }
  std::int8_t i8() { return static_cast<std::int8_t>(u8()); }
  bool empty() const { return p_ >= end_; }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

/// Caps that keep one input fast (the fuzzer is to find bugs, not slow inputs).
struct Caps {
  int max_rings = 3;            ///< outer ring plus holes
  int max_ring_vertices = 10;   ///< per ring
  int max_total_vertices = 16;  ///< over all rings
};

/// One polygon's rings: a byte for the ring count (1..max_rings), then per ring a byte for its
/// vertex count (0..max_ring_vertices; a ring of 0-2 vertices is invalid on purpose) and two signed
/// bytes per vertex, multiplied by `scale`. Small coordinates make collinear and touching
/// configurations, the degenerate cases, likely.
inline std::vector<Ring> decode_rings(Bytes& in, const Caps& caps, Coord scale = 1) {
  std::vector<Ring> rings(1 + in.u8() % caps.max_rings);
  int budget = caps.max_total_vertices;
  for (Ring& ring : rings) {
    int n = std::min<int>(in.u8() % (caps.max_ring_vertices + 1), budget);
    budget -= n;
    for (int i = 0; i < n; ++i) {
      Coord x = in.i8();
      Coord y = in.i8();
      ring.push_back(Point{x * scale, y * scale});
    }
  }
  return rings;
}

/// A valid grid polygon from the bytes, or nothing (invalid rings are the validate target's business).
inline std::optional<PolygonWithHoles> decode_polygon(Bytes& in, const Caps& caps) {
  Result<PolygonWithHoles> r = PolygonWithHoles::from_rings(decode_rings(in, caps));
  if (!r) return std::nullopt;
  return std::move(r).value();
}

inline RatRing to_rat_ring(const Ring& ring, long denominator) {
  RatRing out;
  for (const Point& p : ring) out.emplace_back(mpq_class(p.x, denominator), mpq_class(p.y, denominator));
  return out;
}

/// A set of 1..max_members valid exact polygons (invalid members skipped; the set may end up
/// empty), every coordinate divided by one denominator 1..3 (read first).
inline RatPolygonSet decode_rat_set(Bytes& in, const Caps& caps, int max_members) {
  long denominator = 1 + in.u8() % 3;
  int members = 1 + in.u8() % max_members;
  RatPolygonSet set;
  for (int m = 0; m < members; ++m) {
    std::vector<RatRing> rings;
    for (const Ring& r : decode_rings(in, caps)) rings.push_back(to_rat_ring(r, denominator));
    Result<RatPolygonWithHoles> p = from_rat_rings(std::move(rings));
    if (p) set.push_back(std::move(p).value());
  }
  return set;
}

/// The library's own validation of a result: each polygon with holes passes from_rat_rings, and
/// the set is canonical (canonicalize leaves it unchanged).
inline void check_valid_set(const RatPolygonSet& set, const std::string& what) {
  for (std::size_t i = 0; i < set.size(); ++i) {
    std::vector<RatRing> rings{set[i].outer};
    rings.insert(rings.end(), set[i].holes.begin(), set[i].holes.end());
    Result<RatPolygonWithHoles> r = from_rat_rings(std::move(rings));
    if (!r) fail(what + ": polygon " + std::to_string(i) + " of the result is invalid: " + r.error().describe());
  }
  RatPolygonSet copy = set;
  canonicalize(copy);
  MSUM_FUZZ_CHECK(copy == set, what + ": the result is not canonical");
}

}  // namespace msum::fuzz
