// SPDX-License-Identifier: Apache-2.0
// Differential oracle: msum's Boolean operations must equal CGAL 5.5's Polygon_set_2 exactly.
//
// For every pair (neighbouring countries with shared borders, a country and a shifted copy of
// itself, seeded generated families, hand-made degenerate configurations) and every operation,
// msum's canonical polygons must equal CGAL's polygons, cut at touching vertices and
// canonicalised the same way (boolean_oracle.hpp, canonical_polygons), byte for byte, and the
// areas must be equal as rationals. Difference also runs with the arguments swapped; results are
// fed back (op2(op1(A, B), C) in both libraries). Where the two disagree as point sets, probes
// beside every differing boundary segment, decided by exact point location in A and B, say who
// is right: CGAL is a witness, not the truth. The degenerate part of every intersection (msum's
// BooleanResult::degenerate; CGAL's Polygon_set_2 regularises it away) is checked against its
// independent construction from the inputs' boundaries, and by hand on the squares.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <algorithm>
#include <optional>
#include <tuple>
#include <sstream>

#include "msum/boolean.hpp"
#include "msum/io.hpp"
#include "oracle/cgal_bridge.hpp"
#include "support/boolean_oracle.hpp"
#include "support/exact_region.hpp"
#include "support/generators.hpp"

namespace msum::oracle {
namespace {

std::string country_path(const std::string& a3) { return std::string(MSUM_TEST_DATA) + "/countries/" + a3 + ".geojson"; }

RatPolygonSet rat_set(const PolygonSet& s) {
  RatPolygonSet out;
  for (const PolygonWithHoles& p : s.polygons()) out.push_back(to_rat(p));
  return out;
}

/// The countries on one grid (choose_grid over all of them), as exact polygon sets.
std::vector<RatPolygonSet> load_countries(const std::vector<std::string>& codes, std::string* detail) {
  std::vector<ParsedInput> parsed;
  for (const std::string& c : codes) {
    Result<ParsedInput> in = parse_polygon_file(country_path(c));
    if (!in) throw InputError(in.error());
    parsed.push_back(std::move(in).take());
  }
  std::vector<const ParsedInput*> ptrs;
  for (const ParsedInput& p : parsed) ptrs.push_back(&p);
  Result<GridMapping> grid = choose_grid(ptrs, GridOptions{});
  if (!grid) throw InputError(grid.error());
  std::vector<RatPolygonSet> out;
  for (const ParsedInput& p : parsed) {
    Result<PolygonSet> s = to_polygon_set(p, grid.value());
    if (!s) throw InputError(s.error());
    out.push_back(rat_set(s.value()));
  }
  *detail = "countries/*.geojson on the grid 10^" + std::to_string(grid.value().scale_exponent);
  return out;
}

RatPolygonSet shifted(const RatPolygonSet& s, Coord dx, Coord dy) {
  RatPolygonSet out = s;
  const RatPoint d(Point{dx, dy});
  auto move = [&](RatRing& r) {
    for (RatPoint& p : r) p = RatPoint(p.x() + d.x(), p.y() + d.y());
  };
  for (RatPolygonWithHoles& p : out) {
    move(p.outer);
    for (RatRing& h : p.holes) move(h);
  }
  return out;
}

RatPolygonSet from_rings(const std::vector<std::vector<Ring>>& polygons) {
  RatPolygonSet out;
  for (const std::vector<Ring>& rings : polygons) {
    Result<PolygonWithHoles> p = PolygonWithHoles::from_rings(rings);
    if (!p) throw InputError(p.error());
    out.push_back(to_rat(p.value()));
  }
  return out;
}

Ring square(Coord x0, Coord y0, Coord side) { return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}}; }

struct BoolCase {
  std::string name;  ///< test name (alphanumerics and '_')
  std::string detail;
  RatPolygonSet a, b;
};

void PrintTo(const BoolCase& c, std::ostream* os) { *os << c.name; }

std::string short_text(const mpq_class& v) {
  std::string exact = v.get_str();
  if (exact.size() <= 40) return exact;
  std::ostringstream out;
  out.precision(15);
  out << "~" << v.get_d();
  return out.str();
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// The first polygon of each side that the other lacks, as exact .dat text.
std::string first_difference(const RatPolygonSet& mine, const RatPolygonSet& theirs) {
  std::ostringstream out;
  out << "msum " << mine.size() << " polygons, CGAL " << theirs.size() << "\n";
  for (const auto& [x, y, name] : {std::tuple{&mine, &theirs, "msum"}, std::tuple{&theirs, &mine, "CGAL"}})
    for (const RatPolygonWithHoles& p : *x)
      if (std::find(y->begin(), y->end(), p) == y->end()) {
        out << "first polygon only in " << name << ":\n" << write_dat({p});
        break;
      }
  return out.str();
}

/// msum and CGAL on op(A, B): canonical bytes, exact areas, and where they differ, who is right.
/// Returns msum's result (for feeding back) and CGAL's through `cgal_out`.
BooleanResult check_op(const std::string& label, const RatPolygonSet& a, const RatPolygonSet& b, const CgalPolygonSet& ca,
                       const CgalPolygonSet& cb, BooleanOp op, RatPolygonSet* cgal_out = nullptr) {
  SCOPED_TRACE(label + " " + op_name(op));
  const auto t0 = std::chrono::steady_clock::now();
  BooleanResult mine = boolean_operation(a, b, op);
  const double msum_ms = ms_since(t0);
  const CgalBoolean theirs = cgal_boolean(ca, cb, op);
  if (!theirs.ok) {
    ADD_FAILURE() << theirs.error;
    return mine;
  }
  if (cgal_out != nullptr) *cgal_out = theirs.polygons;
  RatPolygonSet recanon = mine.polygons;
  canonicalize(recanon);
  EXPECT_EQ(recanon, mine.polygons) << "msum's result is not canonical";
  const QRegion ra = region_of(a), rb = region_of(b), rm = region_of(mine.polygons);
  const RegionDiff d = compare_regions(rm, theirs.region);
  const bool same_bytes = mine.polygons == theirs.polygons;
  std::cout << "[boolean] " << label << " " << op_name(op) << ": msum " << msum_ms << " ms, CGAL " << theirs.ms
            << " ms; " << mine.polygons.size() << " polygons, area " << short_text(area(mine.polygons)) << "; "
            << (same_bytes ? "EQUAL" : d.equal() ? "SAME SET, DIFFERENT POLYGONS" : "DIFFERENT") << "\n";
  EXPECT_EQ(area(mine.polygons), area(theirs.polygons)) << "areas differ";
  if (!d.equal()) {
    std::ostringstream report;
    bool msum_right = true, cgal_right = true;
    auto run = [&](const std::vector<BoundarySegment>& segs, const std::string& owner) {
      for (std::size_t i = 0; i < segs.size() && i < 8; ++i) {
        const Adjudication v = adjudicate_boolean(ra, rb, op, rm, theirs.region, segs[i], "msum", "cgal");
        msum_right = msum_right && v.a_right;
        cgal_right = cgal_right && v.b_right;
        report << " segment only in " << owner << ": " << segs[i].to_string() << "\n" << v.report;
      }
    };
    run(d.only_a, "msum");
    run(d.only_b, "cgal");
    ADD_FAILURE() << "msum and CGAL differ as point sets ("
                  << (msum_right && !cgal_right ? "the probes side with msum: a CGAL defect"
                      : cgal_right && !msum_right ? "the probes side with CGAL: an msum defect"
                                                  : "the probes decide nothing")
                  << ")\n"
                  << d.describe("msum", "cgal") << report.str();
  } else {
    EXPECT_TRUE(same_bytes) << "the same point set, but msum's canonical polygons differ from CGAL's cut and "
                               "canonicalised ones (how rings are split or holes assigned at touching vertices)\n"
                            << first_difference(mine.polygons, theirs.polygons);
  }
  if (op == BooleanOp::Intersection) {
    const QPointsAndSegments expected = expected_intersection_degenerate(ra, rb, theirs.region);
    const QPointsAndSegments got = to_q(mine.degenerate);
    EXPECT_EQ(got, expected) << "degenerate part of the intersection\n  msum:     " << got.to_string()
                             << "\n  expected: " << expected.to_string();
  } else {
    EXPECT_TRUE(mine.degenerate.empty()) << "only intersection has a degenerate part: "
                                         << to_q(mine.degenerate).to_string();
  }
  return mine;
}

class BooleanOracle : public ::testing::TestWithParam<BoolCase> {};

TEST_P(BooleanOracle, MsumEqualsCgalExactly) {
  const BoolCase& c = GetParam();
  SCOPED_TRACE("case " + c.name + ": " + c.detail);
  const CgalPolygonSet ca(c.a), cb(c.b);
  for (BooleanOp op : kAllBooleanOps) check_op(c.name, c.a, c.b, ca, cb, op);
  // The one operation that is not symmetric, also the other way round.
  check_op(c.name + " (swapped)", c.b, c.a, cb, ca, BooleanOp::Difference);
}

BoolCase country_pair(const std::string& a3, const std::string& b3) {
  BoolCase c;
  c.name = a3 + "_" + b3;
  std::vector<RatPolygonSet> s = load_countries({a3, b3}, &c.detail);
  c.a = s[0];
  c.b = s[1];
  c.detail = a3 + " and " + b3 + ", " + c.detail;
  return c;
}

BoolCase shifted_copy(const std::string& a3, Coord dx, Coord dy) {
  BoolCase c;
  c.name = a3 + "_shifted_" + std::to_string(dx) + "_" + std::to_string(dy);
  for (char& ch : c.name)
    if (ch == '-') ch = 'm';
  c.a = load_countries({a3}, &c.detail)[0];
  c.b = shifted(c.a, dx, dy);
  c.detail = a3 + " and itself moved by (" + std::to_string(dx) + ", " + std::to_string(dy) + ") grid units, " + c.detail;
  return c;
}

BoolCase generated(gen::Family fa, int na, std::uint64_t sa, gen::Family fb, int nb, std::uint64_t sb, Coord dx = 0,
                   Coord dy = 0, Coord scale = gen::kDefaultScale) {
  BoolCase c;
  const gen::Case a = gen::make_case(fa, na, sa, scale);
  const gen::Case b = gen::make_case(fb, nb, sb, scale);
  c.a = from_rings({a.rings});
  c.b = shifted(from_rings({b.rings}), dx, dy);
  c.detail = a.describe() + " and " + b.describe() + " moved by (" + std::to_string(dx) + ", " + std::to_string(dy) + ")";
  c.name = gen::to_string(fa) + std::to_string(na) + "_s" + std::to_string(sa) + "_" + gen::to_string(fb) +
           std::to_string(nb) + "_s" + std::to_string(sb) + (dx != 0 || dy != 0 ? "_moved" : "") +
           (scale == gen::kDefaultScale ? "" : "_large");
  for (char& ch : c.name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return c;
}

BoolCase hand(const std::string& name, const std::vector<std::vector<Ring>>& a, const std::vector<std::vector<Ring>>& b) {
  return {name, "hand-made", from_rings(a), from_rings(b)};
}

std::vector<BoolCase> country_cases() {
  std::vector<BoolCase> out;
  // Neighbours sharing stretches of border (and overlapping where the simplified borders cross);
  // this land data does not cut Lesotho out of South Africa, so LSO lies inside ZAF (whose two
  // holes are lakes), and Syria has two lakes as holes.
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"ISR", "PSE"}, {"ISR", "JOR"}, {"ISR", "LBN"}, {"LBN", "SYR"}, {"JOR", "SYR"}, {"BDI", "RWA"},
           {"SWZ", "ZAF"}, {"LSO", "ZAF"}, {"AUT", "SVN"}, {"AUT", "LIE"}, {"ALB", "MKD"}})
    out.push_back(country_pair(a, b));
  // A country and its copy moved by a grid unit or a few: many parallel and collinear edges.
  out.push_back(shifted_copy("ISR", 1, 0));
  out.push_back(shifted_copy("ISR", 1, 1));
  out.push_back(shifted_copy("ISR", 7, -3));
  out.push_back(shifted_copy("SYR", 0, 1));
  out.push_back(shifted_copy("SYR", 2, 1));
  out.push_back(shifted_copy("AUT", 1, 1));
  out.push_back(shifted_copy("ZAF", 1, 0));
  out.push_back(shifted_copy("PSE", 0, -2));
  return out;
}

std::vector<BoolCase> generated_cases() {
  using gen::Family;
  const Coord big = gen::kLargeScale;
  return {
      generated(Family::Star, 10, 1, Family::Star, 7, 2),
      generated(Family::Star, 25, 3, Family::RandomSimple, 20, 4),
      generated(Family::RandomSimple, 40, 5, Family::RandomSimple, 40, 6),
      generated(Family::RandomSimple, 200, 7, Family::Star, 60, 8),
      generated(Family::Comb, 8, 9, Family::Comb, 6, 10, 500, 0),
      generated(Family::Comb, 12, 11, Family::Comb, 12, 11, 0, 1),  // a comb on a copy of itself
      generated(Family::Fork, 5, 13, Family::Knife, 10, 14),
      generated(Family::Holes, 4, 15, Family::Star, 12, 16),
      generated(Family::StarHoles, 9, 17, Family::Holes, 4, 18),
      generated(Family::Holes, 9, 19, Family::Holes, 9, 19, 3, 2),  // holes on their shifted copies
      generated(Family::CollinearComb, 6, 21, Family::CollinearComb, 6, 22),
      generated(Family::CollinearComb, 8, 23, Family::CollinearComb, 8, 23, 1, 0),
      generated(Family::CollinearComb, 8, 25, Family::Comb, 5, 26, 0, 3),
      generated(Family::TouchingHoles, 4, 27, Family::Star, 8, 28),
      generated(Family::TouchingHoles, 6, 29, Family::TouchingHoles, 6, 29, 2, 0),
      generated(Family::Star, 12, 31, Family::RandomSimple, 15, 32, 0, 0, big),
      generated(Family::Comb, 8, 33, Family::Knife, 6, 34, 0, 0, big),
      generated(Family::RandomSimple, 600, 35, Family::RandomSimple, 600, 36),
      generated(Family::StarHoles, 25, 37, Family::StarHoles, 25, 37, 1, 1),
  };
}

std::vector<BoolCase> hand_cases() {
  const Ring outer{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Ring hole = square(3, 3, 4);
  return {
      hand("squares_sharing_an_edge", {{square(0, 0, 2)}}, {{square(2, 0, 2)}}),
      hand("squares_sharing_part_of_an_edge", {{square(0, 0, 4)}}, {{square(4, 1, 2)}}),
      hand("squares_touching_at_a_corner", {{square(0, 0, 1)}}, {{square(1, 1, 1)}}),
      hand("square_touching_an_edge_with_a_corner", {{square(0, 0, 4)}}, {{{{4, 2}, {6, 0}, {8, 2}, {6, 4}}}}),
      hand("identical", {{{{0, 0}, {5, 1}, {3, 4}, {1, 3}}}}, {{{{0, 0}, {5, 1}, {3, 4}, {1, 3}}}}),
      hand("nested", {{square(2, 2, 3)}}, {{square(0, 0, 10)}}),
      hand("nested_touching_inside", {{square(0, 2, 3)}}, {{square(0, 0, 10)}}),
      hand("inside_a_hole", {{square(4, 4, 2)}}, {{outer, hole}}),
      hand("filling_a_hole_exactly", {{hole}}, {{outer, hole}}),
      hand("touching_a_hole_from_inside", {{square(3, 3, 2)}}, {{outer, hole}}),
      hand("overlapping_members", {{square(0, 0, 4)}, {square(2, 2, 4)}}, {{square(3, 0, 4)}}),
      hand("crossing_squares", {{square(0, 0, 4)}}, {{{{2, -1}, {5, 2}, {2, 5}, {-1, 2}}}}),
  };
}

std::string case_name(const ::testing::TestParamInfo<BoolCase>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(Countries, BooleanOracle, ::testing::ValuesIn(country_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Generated, BooleanOracle, ::testing::ValuesIn(generated_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(HandMade, BooleanOracle, ::testing::ValuesIn(hand_cases()), case_name);

/// op2(op1(A, B), C), each library fed its own result of op1.
void check_fed_back(const std::string& label, const RatPolygonSet& a, const RatPolygonSet& b, const RatPolygonSet& c) {
  const CgalPolygonSet ca(a), cb(b), cc(c);
  for (BooleanOp op1 : kAllBooleanOps) {
    RatPolygonSet cgal_first;
    const BooleanResult first = check_op(label + " op1", a, b, ca, cb, op1, &cgal_first);
    const CgalPolygonSet cfirst(cgal_first);
    for (BooleanOp op2 : kAllBooleanOps)
      check_op(label + " " + op_name(op1) + " then", first.polygons, c, cfirst, cc, op2);
  }
}

TEST(BooleanFedBack, Countries) {
  std::string detail;
  const std::vector<RatPolygonSet> s = load_countries({"ISR", "PSE", "JOR"}, &detail);
  check_fed_back("ISR PSE JOR", s[0], s[1], s[2]);
  check_fed_back("ISR ISR+(1,1) PSE", s[0], shifted(s[0], 1, 1), s[1]);
}

TEST(BooleanFedBack, Generated) {
  const BoolCase x = generated(gen::Family::Star, 20, 41, gen::Family::Holes, 4, 42);
  const BoolCase y = generated(gen::Family::CollinearComb, 6, 43, gen::Family::CollinearComb, 6, 43, 1, 0);
  check_fed_back("star holes comb", x.a, x.b, y.a);
  check_fed_back("comb comb+(1,0) star", y.a, y.b, x.a);
}

// ---- By hand: what CGAL cannot say (the degenerate part) and a few known answers ------------

RatPoint pt(Coord x, Coord y) { return RatPoint(Point{x, y}); }

TEST(BooleanByHand, SquaresSharingAnEdgeIntersectInTheEdge) {
  const RatPolygonSet a = from_rings({{square(0, 0, 2)}}), b = from_rings({{square(2, 0, 2)}});
  const BooleanResult r = boolean_operation(a, b, BooleanOp::Intersection);
  EXPECT_TRUE(r.polygons.empty());
  EXPECT_TRUE(r.degenerate.points.empty());
  ASSERT_EQ(r.degenerate.segments.size(), 1u);
  EXPECT_EQ(r.degenerate.segments[0], std::make_pair(pt(2, 0), pt(2, 2)));
  const CgalBoolean cg = cgal_boolean(CgalPolygonSet(a), CgalPolygonSet(b), BooleanOp::Intersection);
  ASSERT_TRUE(cg.ok) << cg.error;
  EXPECT_TRUE(cg.polygons.empty());
  // Union and xor are the 4 x 2 rectangle: the shared edge is interior to both.
  const RatPolygonSet rect = from_rings({{{{0, 0}, {4, 0}, {4, 2}, {0, 2}}}});
  EXPECT_EQ(boolean_operation(a, b, BooleanOp::Union).polygons, rect);
  EXPECT_EQ(boolean_operation(a, b, BooleanOp::SymmetricDifference).polygons, rect);
  EXPECT_EQ(boolean_operation(a, b, BooleanOp::Difference).polygons, a);
  // CGAL agrees (a check of the bridge and its canonical form).
  const CgalPolygonSet ca(a), cb(b);
  EXPECT_EQ(cgal_boolean(ca, cb, BooleanOp::Union).polygons, rect);
  EXPECT_EQ(cgal_boolean(ca, cb, BooleanOp::SymmetricDifference).polygons, rect);
  EXPECT_EQ(cgal_boolean(ca, cb, BooleanOp::Difference).polygons, a);
}

TEST(BooleanByHand, SquaresTouchingAtACornerIntersectInThePoint) {
  const RatPolygonSet a = from_rings({{square(0, 0, 1)}}), b = from_rings({{square(1, 1, 1)}});
  const BooleanResult r = boolean_operation(a, b, BooleanOp::Intersection);
  EXPECT_TRUE(r.polygons.empty());
  EXPECT_TRUE(r.degenerate.segments.empty());
  ASSERT_EQ(r.degenerate.points.size(), 1u);
  EXPECT_EQ(r.degenerate.points[0], pt(1, 1));
  // The union is two polygons touching at (1, 1), not one ring through it twice.
  RatPolygonSet both = from_rings({{square(0, 0, 1)}, {square(1, 1, 1)}});
  canonicalize(both);
  EXPECT_EQ(boolean_operation(a, b, BooleanOp::Union).polygons, both);
  EXPECT_EQ(cgal_boolean(CgalPolygonSet(a), CgalPolygonSet(b), BooleanOp::Union).polygons, both);
}

TEST(BooleanByHand, FillingAHoleExactlyLeavesTheHoleBoundaryAsFourSegments) {
  const Ring outer{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const RatPolygonSet a = from_rings({{square(3, 3, 4)}}), b = from_rings({{outer, square(3, 3, 4)}});
  const BooleanResult r = boolean_operation(a, b, BooleanOp::Intersection);
  EXPECT_TRUE(r.polygons.empty());
  EXPECT_TRUE(r.degenerate.points.empty());
  const std::vector<std::pair<RatPoint, RatPoint>> sides = {
      {pt(3, 3), pt(3, 7)}, {pt(3, 3), pt(7, 3)}, {pt(3, 7), pt(7, 7)}, {pt(7, 3), pt(7, 7)}};
  EXPECT_EQ(r.degenerate.segments, sides);
  EXPECT_EQ(boolean_operation(a, b, BooleanOp::Union).polygons, from_rings({{outer}}));
  EXPECT_EQ(cgal_boolean(CgalPolygonSet(a), CgalPolygonSet(b), BooleanOp::Union).polygons, from_rings({{outer}}));
}

TEST(BooleanByHand, CgalBridgeSplitsAPinchedOuterBoundary) {
  // The square minus a pentagon whose apex touches its top edge at (2, 4): CGAL returns one
  // relatively simple outer ring through (2, 4) twice; cut there it is an outer ring and a hole
  // touching it.
  const RatPolygonSet a = from_rings({{square(0, 0, 4)}});
  const RatPolygonSet b = from_rings({{{{1, 1}, {3, 1}, {3, 3}, {2, 4}, {1, 3}}}});
  const CgalBoolean cg = cgal_boolean(CgalPolygonSet(a), CgalPolygonSet(b), BooleanOp::Difference);
  ASSERT_TRUE(cg.ok) << cg.error;
  ASSERT_EQ(cg.polygons.size(), 1u);
  EXPECT_EQ(cg.polygons[0].holes.size(), 1u);
  EXPECT_EQ(area(cg.polygons), mpq_class(16 - 5));
}

}  // namespace
}  // namespace msum::oracle
