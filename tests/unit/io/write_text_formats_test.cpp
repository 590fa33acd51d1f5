// SPDX-License-Identifier: Apache-2.0
// Unit tests of the viewing writers (WKT, GeoJSON) and of parse_format.
#include <gtest/gtest.h>

#include "msum/io.hpp"

namespace msum {
namespace {

RatPoint rp(long x, long y) { return RatPoint(Point{x, y}); }

std::vector<RatPolygonWithHoles> square_with_hole_and_triangle() {
  RatPolygonWithHoles a;
  a.outer = {rp(0, 0), rp(4, 0), rp(4, 4), rp(0, 4)};
  a.holes = {{rp(1, 1), rp(1, 3), rp(3, 3), rp(3, 1)}};
  RatPolygonWithHoles b;
  b.outer = {RatPoint(mpq_class(11, 2), mpq_class(0)), rp(6, 0), RatPoint(mpq_class(6), mpq_class(1, 3))};
  return {a, b};
}

TEST(WriteWkt, EmptyIsMultipolygonEmpty) { EXPECT_EQ(write_wkt({}), "MULTIPOLYGON EMPTY\n"); }

TEST(WriteWkt, ClosedRingsWithRoundTripDoubles) {
  EXPECT_EQ(write_wkt(square_with_hole_and_triangle()),
            "MULTIPOLYGON (((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 3, 3 3, 3 1, 1 1)), "
            "((5.5 0, 6 0, 6 0.3333333333333333, 5.5 0)))\n");
}

TEST(WriteGeoJson, FeatureCollectionOfOneMultiPolygon) {
  EXPECT_EQ(write_geojson(square_with_hole_and_triangle()),
            "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{},"
            "\"geometry\":{\"type\":\"MultiPolygon\",\"coordinates\":[\n"
            "[[[0,0],[4,0],[4,4],[0,4],[0,0]],[[1,1],[1,3],[3,3],[3,1],[1,1]]],\n"
            "[[[5.5,0],[6,0],[6,0.3333333333333333],[5.5,0]]]]}}]}\n");
}

TightSet point_and_segment() {
  TightSet t;
  t.points = {RatPoint(mpq_class(1, 2), mpq_class(7))};
  t.segments = {{rp(3, 1), RatPoint(mpq_class(3), mpq_class(5, 2))}};
  return t;
}

TEST(WriteWkt, TightSetMakesAGeometryCollection) {
  TightSet t = point_and_segment();
  EXPECT_EQ(write_wkt(square_with_hole_and_triangle(), &t),
            "GEOMETRYCOLLECTION (MULTIPOLYGON (((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 3, 3 3, 3 1, 1 1)), "
            "((5.5 0, 6 0, 6 0.3333333333333333, 5.5 0))), POINT (0.5 7), LINESTRING (3 1, 3 2.5))\n");
}

TEST(WriteWkt, EmptyTightSetStillMakesACollection) {
  TightSet none;
  EXPECT_EQ(write_wkt({}, &none), "GEOMETRYCOLLECTION (MULTIPOLYGON EMPTY)\n");
  TightSet t = point_and_segment();
  EXPECT_EQ(write_wkt({}, &t), "GEOMETRYCOLLECTION (MULTIPOLYGON EMPTY, POINT (0.5 7), LINESTRING (3 1, 3 2.5))\n");
}

TEST(WriteGeoJson, TightSetAsMarkedPointAndLineStringFeatures) {
  TightSet t = point_and_segment();
  std::vector<RatPolygonWithHoles> one = {square_with_hole_and_triangle()[1]};
  EXPECT_EQ(write_geojson(one, &t),
            "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{},"
            "\"geometry\":{\"type\":\"MultiPolygon\",\"coordinates\":[\n"
            "[[[5.5,0],[6,0],[6,0.3333333333333333],[5.5,0]]]]}},\n"
            "{\"type\":\"Feature\",\"properties\":{\"msum:tight\":true},"
            "\"geometry\":{\"type\":\"Point\",\"coordinates\":[0.5,7]}},\n"
            "{\"type\":\"Feature\",\"properties\":{\"msum:tight\":true},"
            "\"geometry\":{\"type\":\"LineString\",\"coordinates\":[[3,1],[3,2.5]]}}]}\n");
}

TEST(WriteGeoJson, EmptyTightSetAddsNoFeature) {
  TightSet none;
  EXPECT_EQ(write_geojson(square_with_hole_and_triangle(), &none), write_geojson(square_with_hole_and_triangle()));
}

TEST(WriteGeoJson, EmptySetHasNoCoordinates) {
  EXPECT_EQ(write_geojson({}),
            "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{},"
            "\"geometry\":{\"type\":\"MultiPolygon\",\"coordinates\":[]}}]}\n");
}

TEST(WriteFormat, ParsesEveryNameAndRejectsOthers) {
  EXPECT_EQ(parse_format("dat").value(), Format::Dat);
  EXPECT_EQ(parse_format("wkt").value(), Format::Wkt);
  EXPECT_EQ(parse_format("geojson").value(), Format::GeoJson);
  EXPECT_EQ(parse_format("json").value(), Format::Json);
  EXPECT_EQ(parse_format("svg").value(), Format::Svg);
  auto bad = parse_format("png");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::Unsupported);
  EXPECT_NE(bad.error().message.find("png"), std::string::npos);
}

}  // namespace
}  // namespace msum
