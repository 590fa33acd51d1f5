// SPDX-License-Identifier: Apache-2.0
// The .dat reader: exact coordinates, CGAL's files, the ":K" selector, and one test per defect.
#include <gtest/gtest.h>

#include <filesystem>

#include "msum/io.hpp"

namespace msum {
namespace {

const std::string kData = MSUM_TEST_DATA;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Read, map onto the grid and validate, as the CLI does.
Result<PolygonSet> load(const std::string& spec, GridMapping* mapping = nullptr) {
  Result<ParsedInput> in = parse_polygon_file(spec);
  if (!in) return in.error();
  Result<GridMapping> grid = choose_grid({&in.value()}, {});
  if (!grid) return grid.error();
  if (mapping) *mapping = grid.value();
  return to_polygon_set(in.value(), grid.value());
}

Error load_error(const std::string& spec) {
  Result<PolygonSet> s = load(spec);
  EXPECT_FALSE(s.ok()) << spec;
  return s.ok() ? Error{} : s.error();
}

TEST(ReadDat, ExactCoordinatesOfEveryForm) {
  Result<ParsedInput> in = parse_polygon_text("6\n0 0\n7/2 0\n 0.03\t-1.5e3\n.5 5.\n-2/4 +1\n1225/1 2E-2\n", ".dat");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  ASSERT_EQ(in.value().polygons.size(), 1u);
  ASSERT_EQ(in.value().polygons[0].size(), 1u);
  const RatRing& r = in.value().polygons[0][0];
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(r[1].x(), mpq_class(7, 2));
  EXPECT_EQ(r[2].x(), mpq_class(3, 100));
  EXPECT_EQ(r[2].y(), mpq_class(-1500));
  EXPECT_EQ(r[3].x(), mpq_class(1, 2));
  EXPECT_EQ(r[3].y(), mpq_class(5));
  EXPECT_EQ(r[4].x(), mpq_class(-1, 2));
  EXPECT_EQ(r[4].y(), mpq_class(1));
  EXPECT_EQ(r[5].x(), mpq_class(1225));
  EXPECT_EQ(r[5].y(), mpq_class(1, 50));
}

TEST(ReadDat, DecimalIsNotRoundedThroughDouble) {
  Result<ParsedInput> in = parse_polygon_text("3 0.1 0 498.970460 0 0 0.30000000000000000001", ".dat");
  ASSERT_TRUE(in.ok());
  const RatRing& r = in.value().polygons[0][0];
  EXPECT_EQ(r[0].x(), mpq_class(1, 10));
  EXPECT_EQ(r[1].x(), mpq_class(24948523, 50000));  // 498.970460
  EXPECT_EQ(r[2].y(), mpq_class("30000000000000000001/100000000000000000000"));
}

TEST(ReadDat, PolygonWithHoles) {
  GridMapping m;
  Result<PolygonSet> s = load(kData + "/cgal/test/pwh1.dat", &m);
  ASSERT_TRUE(s.ok()) << s.error().describe();
  EXPECT_EQ(m.scale_exponent, 0);
  ASSERT_EQ(s.value().polygons().size(), 1u);
  const PolygonWithHoles& p = s.value().polygons()[0];
  EXPECT_EQ(p.holes().size(), 1u);
  EXPECT_EQ(p.area(), mpq_class(8));
}

TEST(ReadDat, HoleCountMayBeZero) {
  Result<ParsedInput> in = parse_polygon_text("3 0 0 1 0 0 1 0", ".dat");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  EXPECT_EQ(in.value().polygons[0].size(), 1u);
}

TEST(ReadDat, EveryCgalTestFileReadsAndValidates) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kData + "/cgal/test")) {
    if (entry.path().extension() != ".dat") continue;
    GridMapping m;
    Result<PolygonSet> s = load(entry.path().string(), &m);
    ASSERT_TRUE(s.ok()) << s.error().describe();
    EXPECT_FALSE(s.value().polygons().empty());
    ++files;
  }
  EXPECT_EQ(files, 21);
}

TEST(ReadDat, BothHalvesOfEveryCgalBenchFileReadAndValidate) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kData + "/cgal/bench")) {
    if (entry.path().extension() != ".dat") continue;
    for (const char* k : {":1", ":2"}) {
      Result<PolygonSet> s = load(entry.path().string() + k);
      ASSERT_TRUE(s.ok()) << s.error().describe();
      ASSERT_EQ(s.value().polygons().size(), 1u);
      EXPECT_FALSE(s.value().polygons()[0].has_holes());
      EXPECT_TRUE(s.value().polygons()[0].outer().is_counter_clockwise());
    }
    ++files;
  }
  EXPECT_EQ(files, 6);
}

TEST(ReadDat, BenchFileHalvesMatchTheTestFiles) {
  // chain.dat's P is mchain_part1 reversed (README): the same point set once oriented.
  Result<PolygonSet> a = load(kData + "/cgal/bench/chain.dat:1");
  Result<PolygonSet> b = load(kData + "/cgal/test/mchain_part1.dat");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value().polygons()[0].area(), b.value().polygons()[0].area());
  EXPECT_EQ(a.value().polygons()[0].outer().size(), 82u);
}

TEST(ReadDat, BenchFileWithoutSelectorSaysHowToSelect) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/cgal/bench/fork.dat");
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().code, ErrorCode::Syntax);
  EXPECT_TRUE(has(in.error().message, "fork.dat:1 or")) << in.error().message;
}

TEST(ReadDat, SelectorBeyondTheFile) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/cgal/bench/fork.dat:3");
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().code, ErrorCode::Unsupported);
  EXPECT_TRUE(has(in.error().message, "holds 2")) << in.error().message;
}

TEST(ReadDat, MissingFile) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/no-such-file.dat");
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().code, ErrorCode::Io);
  EXPECT_TRUE(has(in.error().describe(), "no-such-file.dat: cannot open")) << in.error().describe();
}

TEST(ReadDat, DirectoryIsAnIoErrorNotASyntaxError) {
  Result<ParsedInput> in = parse_polygon_file(kData + "/bad");
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().code, ErrorCode::Io);
  EXPECT_TRUE(has(in.error().describe(), "bad: cannot open the file: it is a directory")) << in.error().describe();
}

TEST(ReadDat, ReadsMsumOwnOutputWithAPolygonCount) {
  RatPolygonWithHoles a{to_rat_ring({{0, 0}, {10, 0}, {10, 10}, {0, 10}}), {to_rat_ring({{2, 2}, {2, 4}, {4, 4}, {4, 2}})}};
  RatPolygonWithHoles b{{RatPoint(mpq_class(20), mpq_class(0)), RatPoint(mpq_class(41, 2), mpq_class(0)),
                         RatPoint(mpq_class(20), mpq_class(1, 3))},
                        {}};
  for (const std::vector<RatPolygonWithHoles>& set :
       {std::vector<RatPolygonWithHoles>{a}, std::vector<RatPolygonWithHoles>{a, b}}) {
    Result<ParsedInput> in = parse_polygon_text(write_dat(set), ".dat");
    ASSERT_TRUE(in.ok()) << in.error().describe();
    ASSERT_EQ(in.value().polygons.size(), set.size());
    for (std::size_t p = 0; p < set.size(); ++p) {
      ASSERT_EQ(in.value().polygons[p].size(), 1 + set[p].holes.size());
      EXPECT_EQ(in.value().polygons[p][0], set[p].outer);
      for (std::size_t h = 0; h < set[p].holes.size(); ++h) EXPECT_EQ(in.value().polygons[p][h + 1], set[p].holes[h]);
    }
  }
}

// Found by tests/fuzz/read_wkt: "2" then two triangles also parses in CGAL's layout (an outer ring
// of 2 vertices and holes), which was refused as ambiguous; a ring of 2 vertices is never valid.
TEST(ReadDat, TwoPolygonOutputIsNotAmbiguous) {
  std::vector<RatPolygonWithHoles> set{{to_rat_ring({{0, 8}, {1, 5}, {5, 0}}), {}},
                                       {to_rat_ring({{1, 2}, {2, 0}, {3, 2}}), {}}};
  Result<ParsedInput> in = parse_polygon_text(write_dat(set), ".dat");
  ASSERT_TRUE(in.ok()) << in.error().describe();
  ASSERT_EQ(in.value().polygons.size(), 2u);
  EXPECT_EQ(in.value().polygons[1][0], set[1].outer);
}

TEST(ReadDat, EmptyOuterRingIsEmptyRingNotACrash) {
  Error e = load_error(kData + "/bad/empty-outer-ring.dat");
  EXPECT_EQ(e.code, ErrorCode::EmptyRing);
  EXPECT_EQ(e.ring, 0);
  EXPECT_TRUE(has(e.describe(), "empty-outer-ring.dat: polygon 0, ring 0: ring has no vertices")) << e.describe();
}

TEST(ReadDat, EmptyFile) {
  Result<ParsedInput> in = parse_polygon_text("  \n", ".dat", "e.dat");
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().code, ErrorCode::Syntax);
  EXPECT_TRUE(has(in.error().describe(), "e.dat: file is empty")) << in.error().describe();
}

TEST(ReadDat, TruncatedFileSaysHowFarItGot) {
  Error e = load_error(kData + "/bad/truncated.dat");
  EXPECT_EQ(e.code, ErrorCode::Syntax);
  EXPECT_TRUE(has(e.message, "file ends after 2 of 4 vertices of ring 0")) << e.message;
  EXPECT_EQ(e.ring, 0);
  EXPECT_EQ(e.vertex, 2);
  EXPECT_TRUE(has(e.describe(), "truncated.dat")) << e.describe();
}

TEST(ReadDat, NonNumericTokenIsNamedWithLineAndToken) {
  Error e = load_error(kData + "/bad/non-numeric.dat");
  EXPECT_EQ(e.code, ErrorCode::Syntax);
  EXPECT_TRUE(has(e.message, "expected the y coordinate of vertex 2, found 'abc'")) << e.message;
  EXPECT_TRUE(has(e.message, "(line 4, token 7)")) << e.message;
  EXPECT_EQ(e.vertex, 2);
}

TEST(ReadDat, ZeroDenominator) {
  Error e = load_error(kData + "/bad/zero-denominator.dat");
  EXPECT_EQ(e.code, ErrorCode::Syntax);
  EXPECT_TRUE(has(e.message, "zero denominator")) << e.message;
}

TEST(ReadDat, NonIntegerVertexCount) {
  Result<ParsedInput> in = parse_polygon_text("3.5 0 0 1 0 0 1", ".dat");
  ASSERT_FALSE(in.ok());
  EXPECT_TRUE(has(in.error().message, "expected the vertex count of the outer ring")) << in.error().message;
}

TEST(ReadDat, TrailingToken) {
  Error e = load_error(kData + "/bad/trailing-token.dat");
  EXPECT_EQ(e.code, ErrorCode::Syntax);
  EXPECT_TRUE(has(e.message, "unexpected '7' after the last ring")) << e.message;
}

TEST(ReadDat, OutOfRange) {
  Error e = load_error(kData + "/regress/integer-beyond-2-31-translated.dat");
  EXPECT_EQ(e.code, ErrorCode::OutOfRange);
  EXPECT_EQ(e.ring, 0);
  EXPECT_EQ(e.vertex, 1);
  EXPECT_TRUE(has(e.message, "x coordinate 3000000000")) << e.message;
}

TEST(ReadDat, InexactThird) {
  Error e = load_error(kData + "/regress/third-not-a-decimal.dat");
  EXPECT_EQ(e.code, ErrorCode::Inexact);
  EXPECT_EQ(e.vertex, 1);
  EXPECT_TRUE(has(e.message, "1/3")) << e.message;
  EXPECT_TRUE(has(e.message, "other than 2 and 5")) << e.message;
}

struct BadCase {
  const char* file;
  ErrorCode code;
  int ring;
  int vertex;
  const char* says;
};

class ReadDatBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(ReadDatBad, NamesTheDefect) {
  const BadCase& c = GetParam();
  Error e = load_error(kData + "/bad/" + c.file);
  EXPECT_EQ(e.code, c.code) << e.describe();
  EXPECT_EQ(e.ring, c.ring) << e.describe();
  EXPECT_EQ(e.vertex, c.vertex) << e.describe();
  EXPECT_EQ(e.polygon, 0) << e.describe();
  EXPECT_TRUE(has(e.message, c.says)) << e.describe();
  EXPECT_TRUE(has(e.describe(), c.file)) << e.describe();
}

INSTANTIATE_TEST_SUITE_P(
    Files, ReadDatBad,
    ::testing::Values(
        BadCase{"self-intersection-bowtie.dat", ErrorCode::SelfIntersection, 0, 0, "edge 0-1 crosses edge 2-3"},
        BadCase{"repeated-vertex.dat", ErrorCode::RepeatedVertex, 0, 5, "vertex 5 repeats vertex 2"},
        BadCase{"zero-length-edge.dat", ErrorCode::ZeroLengthEdge, 0, 2, "vertices 1 and 2"},
        BadCase{"zero-area.dat", ErrorCode::ZeroArea, 0, -1, "collinear"},
        BadCase{"too-few-vertices.dat", ErrorCode::TooFewVertices, 0, -1, "2 distinct vertices"},
        BadCase{"t-junction.dat", ErrorCode::SelfIntersection, 0, 3, "vertex 3 (2, 0) lies on edge 0-1"},
        BadCase{"spike.dat", ErrorCode::SelfIntersection, 0, 3, "edge 1-2"},
        BadCase{"hole-outside.dat", ErrorCode::HoleOutside, 1, 0, "not inside the outer ring"},
        BadCase{"hole-crossing-outer.dat", ErrorCode::HoleCrossing, 1, 1, "edge 1-2 of ring 1 crosses edge 1-2 of ring 0"},
        BadCase{"hole-sharing-edge.dat", ErrorCode::HoleCrossing, 1, 0, "edge 0-1 of ring 1 overlaps edge 0-1 of ring 0"},
        BadCase{"hole-through-outer-edge.dat", ErrorCode::HoleCrossing, 1, 0, "ring 1 crosses ring 0 at (5, 0)"},
        BadCase{"hole-inside-hole.dat", ErrorCode::HoleOutside, 2, 0, "lies inside hole ring 1"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name;
      for (const char* p = info.param.file; *p && *p != '.'; ++p) name += *p == '-' ? '_' : *p;
      return name;
    });

}  // namespace
}  // namespace msum
