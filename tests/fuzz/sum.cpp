// SPDX-License-Identifier: Apache-2.0
// Fuzz target: the sum pipeline on two fuzzed polygons, every decomposition and union, grid and rational paths.
#include "fuzz_support.hpp"
#include "msum/sum.hpp"

namespace {

using namespace msum;

std::string text(const std::vector<RatPolygonWithHoles>& polygons) {
  std::string s;
  for (const RatPolygonWithHoles& p : polygons) {
    s += "outer:";
    for (const RatPoint& v : p.outer) s += " (" + v.to_string() + ")";
    s += "\n";
  }
  return s;
}

SumResult sum_or_fail(const PolygonSet& p, const PolygonSet& q, const SumOptions& options, const std::string& what) {
  Result<SumResult> r = minkowski_sum(p, q, options);
  if (!r) fuzz::fail(what + " refused valid polygons: " + r.error().describe());
  return std::move(r).value();
}

void run(fuzz::Bytes& in) {
  std::uint8_t choice = in.u8();
  std::optional<PolygonWithHoles> a = fuzz::decode_polygon(in, fuzz::Caps{2, 8, 10});
  std::optional<PolygonWithHoles> b = fuzz::decode_polygon(in, fuzz::Caps{2, 8, 10});
  if (!a || !b) return;
  PolygonSet p({*a}), q({*b});

  SumOptions base;
  base.tight_set = true;
  const SumResult reference = sum_or_fail(p, q, base, "the default sum");
  const std::string ref = text(reference.polygons);
  fuzz::check_valid_set(reference.polygons, "the default sum");

  // Brunn-Minkowski: sqrt(area(P + Q)) >= sqrt(area P) + sqrt(area Q), decided exactly:
  // S - a - b >= 0 and (S - a - b)^2 >= 4ab.
  mpq_class s = area(reference.polygons), pa = a->area(), qa = b->area();
  mpq_class slack = s - pa - qa;
  MSUM_FUZZ_CHECK(slack >= 0 && slack * slack >= 4 * pa * qa, "Brunn-Minkowski fails:\n" + ref);
  // Every sum of two outer vertices lies in the sum.
  for (const Point& u : a->outer().vertices())
    for (const Point& v : b->outer().vertices()) {
      RatPoint w = RatPoint(u) + RatPoint(v);
      bool inside = false;
      for (const RatPolygonWithHoles& r : reference.polygons) {
        bool in_r = locate(r.outer, w) != Location::Outside;
        for (const RatRing& h : r.holes) in_r = in_r && locate(h, w) != Location::Inside;
        inside = inside || in_r;
      }
      MSUM_FUZZ_CHECK(inside, "a vertex sum outside the sum:\n" + ref);
    }

  // Every decomposition (the name table), every union, the rational path: the same bytes.
  for (DecompositionMethod method : all_decomposition_methods()) {
    SumOptions o;
    o.method = SumMethod::Decomposition;
    o.decomposition_p.method = method;
    o.decomposition_q.method = all_decomposition_methods()[choice % all_decomposition_methods().size()];
    std::string what = std::string("decomposition ") + std::string(to_string(method)) + " + " +
                       std::string(to_string(o.decomposition_q.method));
    SumResult r = sum_or_fail(p, q, o, what);
    MSUM_FUZZ_CHECK(r.polygons == reference.polygons, what + " gives another sum:\n" + text(r.polygons) + "vs\n" + ref);
  }
  for (UnionMethod u : {UnionMethod::Arrangement, UnionMethod::Incremental, UnionMethod::DivideConquer}) {
    SumOptions o;
    o.method = SumMethod::Decomposition;
    o.union_method = u;
    o.tight_set = (choice & 1) != 0;
    std::string what = std::string("union ") + std::string(to_string(u));
    SumResult r = sum_or_fail(p, q, o, what);
    MSUM_FUZZ_CHECK(r.polygons == reference.polygons, what + " gives another sum:\n" + text(r.polygons) + "vs\n" + ref);
    if (o.tight_set) MSUM_FUZZ_CHECK(r.tight == reference.tight, what + " gives another tight set");
  }
  // The convolutions: the same bytes and the same tight set, from their own arrangement.
  for (SumMethod m : {SumMethod::ReducedConvolution, SumMethod::FullConvolution}) {
    SumOptions o;
    o.method = m;
    o.tight_set = true;
    std::string what = std::string("method ") + std::string(to_string(m));
    SumResult r = sum_or_fail(p, q, o, what);
    MSUM_FUZZ_CHECK(r.polygons == reference.polygons, what + " gives another sum:\n" + text(r.polygons) + "vs\n" + ref);
    MSUM_FUZZ_CHECK(r.tight == reference.tight, what + " gives another tight set");
  }
  SumOptions rational = base;
  rational.force_rational = true;
  Result<SumResult> r = minkowski_sum(RatPolygonSet{to_rat(*a)}, RatPolygonSet{to_rat(*b)}, rational);
  if (!r) fuzz::fail("the rational path refused valid polygons: " + r.error().describe());
  MSUM_FUZZ_CHECK(r.value().polygons == reference.polygons, "the rational path gives another sum:\n" + text(r.value().polygons) + "vs\n" + ref);
  MSUM_FUZZ_CHECK(r.value().tight == reference.tight, "the rational path gives another tight set");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  msum::fuzz::Bytes in(data, size);
  return msum::fuzz::guarded([&] { run(in); });
}
