// SPDX-License-Identifier: Apache-2.0
// Fuzz target: every Boolean operation on two fuzzed exact polygon sets; valid results and exact area identities.
#include "fuzz_support.hpp"
#include "msum/boolean.hpp"

namespace {

using namespace msum;

RatPolygonSet op(const RatPolygonSet& a, const RatPolygonSet& b, BooleanOp o) {
  BooleanResult r = boolean_operation(a, b, o);
  fuzz::check_valid_set(r.polygons, std::string(to_string(o)));
  if (o != BooleanOp::Intersection)
    MSUM_FUZZ_CHECK(r.degenerate.empty(), std::string(to_string(o)) + " has degenerate parts");
  return r.polygons;
}

void run(fuzz::Bytes& in) {
  fuzz::Caps caps{2, 8, 10};
  RatPolygonSet a = fuzz::decode_rat_set(in, caps, 3);
  RatPolygonSet b = fuzz::decode_rat_set(in, caps, 3);

  // Members of one set may overlap: the regularised set is its union with nothing.
  mpq_class area_a = area(op(a, {}, BooleanOp::Union));
  mpq_class area_b = area(op(b, {}, BooleanOp::Union));
  RatPolygonSet u = op(a, b, BooleanOp::Union);
  RatPolygonSet i = op(a, b, BooleanOp::Intersection);
  RatPolygonSet d = op(a, b, BooleanOp::Difference);
  RatPolygonSet x = op(a, b, BooleanOp::SymmetricDifference);
  mpq_class au = area(u), ai = area(i), ad = area(d), ax = area(x);
  MSUM_FUZZ_CHECK(au <= area_a + area_b, "area(A u B) > area A + area B");
  MSUM_FUZZ_CHECK(au + ai == area_a + area_b, "area(A u B) + area(A n B) != area A + area B");
  MSUM_FUZZ_CHECK(ad == area_a - ai, "area(A \\ B) != area A - area(A n B)");
  MSUM_FUZZ_CHECK(ax == au - ai, "area(A xor B) != area(A u B) - area(A n B)");
  // The symmetric operations do not depend on the order of their operands.
  MSUM_FUZZ_CHECK(op(b, a, BooleanOp::Union) == u, "union is not symmetric");
  MSUM_FUZZ_CHECK(op(b, a, BooleanOp::Intersection) == i, "intersection is not symmetric");
  MSUM_FUZZ_CHECK(op(b, a, BooleanOp::SymmetricDifference) == x, "xor is not symmetric");
  // A xor B = (A \ B) u (B \ A), as sets: the same canonical bytes.
  MSUM_FUZZ_CHECK(op(d, op(b, a, BooleanOp::Difference), BooleanOp::Union) == x, "xor is not the union of both differences");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  msum::fuzz::Bytes in(data, size);
  return msum::fuzz::guarded([&] { run(in); });
}
