// SPDX-License-Identifier: Apache-2.0
// Unit tests of the exact .dat writers (sets of polygons with holes, and convex pieces).
#include <gtest/gtest.h>

#include "msum/io.hpp"

namespace msum {
namespace {

RatPoint rp(long x, long y) { return RatPoint(Point{x, y}); }
RatPoint rq(long xn, long xd, long yn, long yd) { return RatPoint(mpq_class(xn, xd), mpq_class(yn, yd)); }

TEST(WriteDat, EmptySetIsACountOfZero) { EXPECT_EQ(write_dat({}), "0\n"); }

TEST(WriteDat, SquareWithHoleIntegersPrintAsIntegers) {
  RatPolygonWithHoles p;
  p.outer = {rp(0, 0), rp(4, 0), rp(4, 4), rp(0, 4)};
  p.holes = {{rp(1, 1), rp(1, 3), rp(3, 3), rp(3, 1)}};
  EXPECT_EQ(write_dat({p}),
            "1\n"
            "4\n0 0\n4 0\n4 4\n0 4\n"
            "1\n"
            "4\n1 1\n1 3\n3 3\n3 1\n");
}

TEST(WriteDat, RationalsPrintExactlyInLowestTerms) {
  RatPolygonWithHoles p;
  p.outer = {rq(-7, 2, 0, 1), rq(14, 4, 0, 1), rq(0, 1, 1, 3)};
  RatPolygonWithHoles second;
  second.outer = {rp(10, 10), rp(11, 10), rp(10, 11)};
  EXPECT_EQ(write_dat({p, second}),
            "2\n"
            "3\n-7/2 0\n7/2 0\n0 1/3\n0\n"
            "3\n10 10\n11 10\n10 11\n0\n");
}

TEST(WritePiecesDat, CountThenEachPiece) {
  std::vector<ConvexPiece> pieces = {{rp(0, 0), rp(1, 0), rp(0, 1)}, {rp(1, 0), rq(3, 2, 1, 2), rp(1, 1), rp(0, 1)}};
  EXPECT_EQ(write_pieces_dat(pieces),
            "2\n"
            "3\n0 0\n1 0\n0 1\n"
            "4\n1 0\n3/2 1/2\n1 1\n0 1\n");
}

TEST(WriteNumbers, ExactAndDoubleText) {
  EXPECT_EQ(to_exact_string(mpq_class(-6, 4)), "-3/2");
  EXPECT_EQ(to_exact_string(mpq_class(8, 4)), "2");
  EXPECT_EQ(to_double_string(mpq_class(1, 10)), "0.1");
  EXPECT_EQ(to_double_string(mpq_class(-7, 2)), "-3.5");
  EXPECT_EQ(to_double_string(mpq_class(0)), "0");
  EXPECT_EQ(to_double_string(mpq_class(2147483647)), "2147483647");
}

TEST(WriteNumbers, DoublesAreRoundedToNearestNotTruncated) {
  EXPECT_EQ(to_double_string(mpq_class(-1, 10)), "-0.1");
  EXPECT_EQ(to_double_string(mpq_class(2, 3)), "0.6666666666666666");
  EXPECT_EQ(to_double_string(mpq_class(7, 100000)), "7e-05");
  EXPECT_EQ(to_double_string(mpq_class(12345678901, 1000)), "12345678.901");
}

}  // namespace
}  // namespace msum
