// SPDX-License-Identifier: Apache-2.0
// Differential oracle: msum's exact sums must equal CGAL 5.5's as point sets, exactly.
//
// For every pair (CGAL's test and bench pairs, and seeded generated families) CGAL computes the
// sum by reduced convolution and, as a cross-check, by vertical decomposition; msum computes it
// with every applicable decomposition. Results are compared by exact area and canonical boundary
// (exact_region.hpp). Where results differ, the point oracle (z in P + Q iff P meets z - Q) is
// asked at probes beside every differing boundary segment, and decides who is right: a CGAL
// answer that the oracle refutes is a CGAL defect (5.5 loses holes in reduced convolution on
// some inputs), never a licence for msum to differ from the truth.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>

#include "msum/io.hpp"
#include "msum/sum.hpp"
#include "oracle/cgal_bridge.hpp"
#include "support/exact_region.hpp"
#include "support/generators.hpp"

namespace msum::oracle {
namespace {

std::string data_path(const std::string& rel) { return std::string(MSUM_TEST_DATA) + "/cgal/" + rel; }

struct PairSpec {
  std::string name;  ///< test name (alphanumerics and '_')
  // A file pair (specs as msum reads them, with ":1"/":2" selectors for bench files) ...
  std::string file_p, file_q;
  // ... or a generated pair.
  std::optional<gen::Family> family_p, family_q;
  int size_p = 0, size_q = 0;
  std::uint64_t seed_p = 0, seed_q = 0;
  Coord scale = gen::kDefaultScale;
};

/// gtest prints the parameter in test listings (and so in ctest names): the name is enough.
void PrintTo(const PairSpec& s, std::ostream* os) { *os << s.name; }

struct LoadedPair {
  std::string detail;  ///< how to reproduce (files, or families with seeds)
  PolygonSet p, q;
};

LoadedPair load(const PairSpec& s) {
  LoadedPair out;
  if (!s.file_p.empty()) {
    Result<ParsedInput> a = parse_polygon_file(data_path(s.file_p));
    Result<ParsedInput> b = parse_polygon_file(data_path(s.file_q));
    if (!a) throw InputError(a.error());
    if (!b) throw InputError(b.error());
    Result<GridMapping> grid = choose_grid({&a.value(), &b.value()}, GridOptions{});
    if (!grid) throw InputError(grid.error());
    out.p = to_polygon_set(a.value(), grid.value()).take();
    out.q = to_polygon_set(b.value(), grid.value()).take();
    out.detail = s.file_p + " + " + s.file_q + " (grid 10^" + std::to_string(grid.value().scale_exponent) + ")";
  } else {
    const gen::Case a = gen::make_case(*s.family_p, s.size_p, s.seed_p, s.scale);
    const gen::Case b = gen::make_case(*s.family_q, s.size_q, s.seed_q, s.scale);
    out.p = gen::to_polygon_set(a.rings);
    out.q = gen::to_polygon_set(b.rings);
    out.detail = a.describe() + " + " + b.describe();
  }
  return out;
}

bool any_holes(const PolygonSet& s) {
  for (const PolygonWithHoles& p : s.polygons())
    if (p.has_holes()) return true;
  return false;
}

/// Exact when short, else a double approximation (areas of sums have long denominators).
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

/// Probes beside up to `cap` differing segments on each side; a is msum's (or one CGAL
/// strategy's) region, b the other.
struct Judgement {
  bool a_right = true, b_right = true;
  std::string report;
};
Judgement judge(const QRegion& p, const QRegion& q, const QRegion& a, const QRegion& b, const RegionDiff& d,
                const std::string& name_a, const std::string& name_b, std::size_t cap = 12) {
  Judgement j;
  std::ostringstream out;
  auto run = [&](const std::vector<BoundarySegment>& segs, const std::string& owner) {
    for (std::size_t i = 0; i < segs.size() && i < cap; ++i) {
      const Adjudication v = adjudicate(p, q, a, b, segs[i], name_a, name_b);
      j.a_right = j.a_right && v.a_right;
      j.b_right = j.b_right && v.b_right;
      out << " segment only in " << owner << ": " << segs[i].to_string() << "\n" << v.report;
    }
  };
  run(d.only_a, name_a);
  run(d.only_b, name_b);
  j.report = out.str();
  return j;
}

/// The sum of a pair of single polygons, by CGAL, or nullopt with a message.
std::optional<CgalSum> cgal_sum(const PolygonSet& p, const PolygonSet& q, CgalMethod m, std::string* why) {
  if (p.polygons().size() != 1 || q.polygons().size() != 1) {
    *why = "the oracle sums single polygons (with holes) only";
    return std::nullopt;
  }
  CgalSum s = cgal_minkowski_sum(CgalPolygon(p.polygons()[0]), CgalPolygon(q.polygons()[0]), m);
  if (!s.ok) {
    *why = s.error;
    return std::nullopt;
  }
  return s;
}

/// The trusted reference: CGAL's reduced convolution, unless vertical decomposition disagrees and
/// the point oracle sides with it.
struct Reference {
  QRegion region;
  std::string name;
  std::string notes;
};

Reference reference_for(const QRegion& rp, const QRegion& rq, const PolygonSet& p, const PolygonSet& q) {
  std::string why_rc, why_vd;
  const std::optional<CgalSum> rc = cgal_sum(p, q, CgalMethod::ReducedConvolution, &why_rc);
  const std::optional<CgalSum> vd = cgal_sum(p, q, CgalMethod::VerticalDecomposition, &why_vd);
  if (!rc && !vd) throw std::runtime_error("CGAL failed: " + why_rc + "; " + why_vd);
  if (!rc) return {vd->region, to_string(CgalMethod::VerticalDecomposition), "reduced convolution failed: " + why_rc};
  if (!vd) return {rc->region, to_string(CgalMethod::ReducedConvolution), "vertical decomposition failed: " + why_vd};
  const RegionDiff d = compare_regions(rc->region, vd->region);
  std::ostringstream notes;
  notes << "CGAL reduced convolution " << rc->ms << " ms, vertical decomposition " << vd->ms << " ms";
  if (d.equal()) return {rc->region, to_string(CgalMethod::ReducedConvolution), notes.str()};
  const Judgement j = judge(rp, rq, rc->region, vd->region, d, "cgal-rc", "cgal-vertical");
  notes << "; CGAL strategies DISAGREE:\n" << d.describe("cgal-rc", "cgal-vertical") << j.report;
  if (!j.a_right && j.b_right) return {vd->region, to_string(CgalMethod::VerticalDecomposition), notes.str()};
  return {rc->region, to_string(CgalMethod::ReducedConvolution), notes.str()};
}

struct MsumMethod {
  std::string name;
  SumOptions options;
  bool triangulation = false;  ///< n - 2 pieces per operand: only on small pairs (see below)
};

/// Triangulations make (n_P - 2)(n_Q - 2) convex sums (the paper's Section 4.2: far too many);
/// the oracle runs them where that is at most this many.
constexpr std::size_t kMaxTriangulatedSums = 2500;

const char* union_name(UnionMethod u) {
  switch (u) {
    case UnionMethod::Arrangement: return "arrangement";
    case UnionMethod::Incremental: return "incremental";
    case UnionMethod::DivideConquer: return "divide-conquer";
  }
  return "?";
}

/// Every decomposition with the default union; the paper's three methods (greedy-convex, slab,
/// angle-bisector) also with the other two unions; then the convolution methods. (Every union
/// gives the same bytes through every decomposition: tests/property/methods_agree_test.cpp.)
std::vector<MsumMethod> msum_methods() {
  using M = DecompositionMethod;
  std::vector<MsumMethod> out;
  for (DecompositionMethod m : all_decomposition_methods()) {
    const bool all_unions = m == M::GreedyConvex || m == M::Slab || m == M::AngleBisector;
    for (UnionMethod u : {UnionMethod::DivideConquer, UnionMethod::Arrangement, UnionMethod::Incremental}) {
      if (u != UnionMethod::DivideConquer && !all_unions) continue;
      MsumMethod mm;
      mm.name = std::string(to_string(m)) + "/" + union_name(u);
      mm.options.method = SumMethod::Decomposition;
      mm.options.decomposition_p.method = m;
      mm.options.decomposition_q.method = m;
      mm.options.union_method = u;
      mm.triangulation = m == M::NaiveTriangulation || m == M::MinMaxDegreeTriangulation ||
                         m == M::MinDegreeSquaresTriangulation;
      out.push_back(mm);
    }
  }
  for (SumMethod m : {SumMethod::ReducedConvolution, SumMethod::FullConvolution, SumMethod::Auto}) {
    MsumMethod mm;
    mm.name = std::string(to_string(m));
    mm.options.method = m;
    out.push_back(mm);
  }
  return out;
}

class CgalOracle : public ::testing::TestWithParam<PairSpec> {};
class CgalStrategies : public ::testing::TestWithParam<PairSpec> {};

TEST_P(CgalOracle, MsumEqualsCgalExactly) {
  const PairSpec& spec = GetParam();
  const LoadedPair pair = load(spec);
  SCOPED_TRACE("pair " + spec.name + ": " + pair.detail);
  const QRegion rp = region_of(pair.p), rq = region_of(pair.q);
  auto t0 = std::chrono::steady_clock::now();
  const Reference ref = reference_for(rp, rq, pair.p, pair.q);
  std::cout << "[oracle] " << spec.name << ": " << pair.detail << "\n[oracle]   " << ref.notes << " ("
            << ms_since(t0) << " ms in all); reference " << ref.name << ", area " << short_text(area(ref.region))
            << "\n";
  std::optional<std::vector<RatPolygonWithHoles>> first_output;
  std::string first_name;
  const std::size_t triangulated_sums =
      (pair.p.vertex_count() > 2 ? pair.p.vertex_count() - 2 : 1) * (pair.q.vertex_count() > 2 ? pair.q.vertex_count() - 2 : 1);
  for (const MsumMethod& m : msum_methods()) {
    if (m.triangulation && triangulated_sums > kMaxTriangulatedSums) {
      std::cout << "[oracle]   msum " << m.name << ": skipped (" << triangulated_sums << " convex sums)\n";
      continue;
    }
    SCOPED_TRACE("msum method " + m.name);
    t0 = std::chrono::steady_clock::now();
    Result<SumResult> r = minkowski_sum(pair.p, pair.q, m.options);
    const double ms = ms_since(t0);
    if (!r) {
      if (r.error().code == ErrorCode::Unsupported) {
        std::cout << "[oracle]   msum " << m.name << ": not built yet (" << r.error().message << ")\n";
        continue;
      }
      ADD_FAILURE() << "msum failed: " << r.error().describe();
      continue;
    }
    const std::vector<RatPolygonWithHoles>& polys = r.value().polygons;
    std::vector<RatPolygonWithHoles> recanon = polys;
    canonicalize(recanon);
    EXPECT_EQ(recanon, polys) << "msum output is not canonical";
    const QRegion mine = region_of(polys);
    const RegionDiff d = compare_regions(mine, ref.region);
    std::cout << "[oracle]   msum " << m.name << ": " << ms << " ms, " << r.value().stats.pieces_p << "x"
              << r.value().stats.pieces_q << " pieces, " << (d.equal() ? "EQUAL" : "DIFFERENT") << "\n";
    if (!d.equal()) {
      const Judgement j = judge(rp, rq, mine, ref.region, d, "msum", ref.name);
      if (j.a_right && !j.b_right) {
        std::cout << "[oracle]   the point oracle sides with msum against " << ref.name << " (CGAL defect):\n"
                  << d.describe("msum", ref.name) << j.report;
      } else {
        ADD_FAILURE() << "pair " << spec.name << " (" << pair.detail << "), method " << m.name << "\n"
                      << d.describe("msum", ref.name) << j.report;
      }
    }
    // Every method prints the same canonical output (DESIGN.md, "Exactness contract").
    if (!first_output) {
      first_output = polys;
      first_name = m.name;
    } else {
      EXPECT_EQ(*first_output, polys) << "canonical output of " << m.name << " differs from " << first_name;
    }
  }
}

/// CGAL's strategies against each other (no msum involved): where they disagree, the point
/// oracle must find the wrong one. This checks the comparison and the adjudication machinery on
/// real data, and documents CGAL 5.5's defects.
TEST_P(CgalStrategies, AgreeOrThePointOracleFindsTheCulprit) {
  const PairSpec& spec = GetParam();
  const LoadedPair pair = load(spec);
  SCOPED_TRACE("pair " + spec.name + ": " + pair.detail);
  const QRegion rp = region_of(pair.p), rq = region_of(pair.q);
  const bool holes = any_holes(pair.p) || any_holes(pair.q);
  std::string why;
  const std::optional<CgalSum> rc = cgal_sum(pair.p, pair.q, CgalMethod::ReducedConvolution, &why);
  ASSERT_TRUE(rc) << why;
  for (CgalMethod m : all_cgal_methods()) {
    if (m == CgalMethod::ReducedConvolution || !cgal_accepts(m, holes)) continue;
    const std::optional<CgalSum> other = cgal_sum(pair.p, pair.q, m, &why);
    if (!other) {
      std::cout << "[oracle] " << spec.name << ": " << to_string(m) << " failed: " << why << "\n";
      continue;
    }
    const RegionDiff d = compare_regions(rc->region, other->region);
    std::cout << "[oracle] " << spec.name << ": cgal-rc " << rc->ms << " ms vs " << to_string(m) << " " << other->ms
              << " ms: " << (d.equal() ? "EQUAL" : "DIFFERENT") << "\n";
    if (d.equal()) continue;
    const Judgement j = judge(rp, rq, rc->region, other->region, d, "cgal-rc", to_string(m));
    std::cout << d.describe("cgal-rc", to_string(m)) << j.report;
    EXPECT_NE(j.a_right, j.b_right) << "the point oracle cannot tell which CGAL strategy is wrong\n"
                                    << d.describe("cgal-rc", to_string(m)) << j.report;
  }
}

PairSpec file_pair(const std::string& name, const std::string& p, const std::string& q) {
  PairSpec s;
  s.name = name;
  s.file_p = p;
  s.file_q = q;
  return s;
}

std::vector<PairSpec> file_pairs() {
  std::vector<PairSpec> out;
  const std::vector<std::pair<std::string, std::string>> test_pairs = {
      {"comb_part1", "comb_part2"}, {"fork_part1", "fork_part2"}, {"knife_part1", "knife_part2"},
      {"random_part1", "random_part2"}, {"star_50_1", "star_50_2"}, {"pwh1", "pwh1"},
      {"pwh2", "pwh2"}, {"pwh1", "pwh2"}, {"pwh3", "pwh1"}, {"pwh3", "pwh2"}};
  for (const auto& [a, b] : test_pairs)
    out.push_back(file_pair("test_" + a + "_" + b, "test/" + a + ".dat", "test/" + b + ".dat"));
  for (const char* f : {"chain", "comb", "fork", "knife", "random", "random2"})
    out.push_back(file_pair(std::string("bench_") + f, std::string("bench/") + f + ".dat:1",
                            std::string("bench/") + f + ".dat:2"));
  // One operand in the other's hole (tests/data/holes/README.md), both orders.
  const std::vector<std::pair<std::string, std::string>> hole_pairs = {
      {"frame40", "square10_in_hole"}, {"frame40", "square39_in_hole"}, {"frame40", "square40_fits_hole"},
      {"frame40", "frame10_in_hole"},  {"big_frame", "big_square_unit_gap"}, {"l_hole", "l20"}};
  for (const auto& [a, b] : hole_pairs) {
    out.push_back(file_pair("holes_" + a + "_" + b, "../holes/" + a + ".dat", "../holes/" + b + ".dat"));
    out.push_back(file_pair("holes_" + b + "_" + a, "../holes/" + b + ".dat", "../holes/" + a + ".dat"));
  }
  return out;
}

PairSpec gen_pair(gen::Family fp, int np, std::uint64_t sp, gen::Family fq, int nq, std::uint64_t sq,
                  Coord scale = gen::kDefaultScale) {
  PairSpec s;
  s.family_p = fp;
  s.family_q = fq;
  s.size_p = np;
  s.size_q = nq;
  s.seed_p = sp;
  s.seed_q = sq;
  s.scale = scale;
  std::string name = gen::to_string(fp) + std::to_string(np) + "_s" + std::to_string(sp) + "_" +
                     gen::to_string(fq) + std::to_string(nq) + "_s" + std::to_string(sq) +
                     (scale == gen::kDefaultScale ? "" : "_large");
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  s.name = name;
  return s;
}

std::vector<PairSpec> generated_pairs() {
  using gen::Family;
  const Coord big = gen::kLargeScale;
  std::vector<PairSpec> out = {
      gen_pair(Family::Star, 10, 1, Family::Star, 7, 2),
      gen_pair(Family::Star, 25, 3, Family::RandomSimple, 20, 4),
      gen_pair(Family::Comb, 8, 5, Family::Comb, 4, 6),
      gen_pair(Family::Fork, 5, 7, Family::Fork, 3, 8),
      gen_pair(Family::Knife, 12, 9, Family::Knife, 4, 10),
      gen_pair(Family::RandomSimple, 40, 11, Family::RandomSimple, 25, 12),
      gen_pair(Family::Holes, 4, 13, Family::Star, 6, 14),
      gen_pair(Family::StarHoles, 4, 15, Family::RandomSimple, 10, 16),
      gen_pair(Family::Holes, 9, 17, Family::Holes, 4, 18),
      gen_pair(Family::CollinearComb, 6, 19, Family::CollinearComb, 4, 20),
      gen_pair(Family::CollinearComb, 8, 21, Family::Comb, 5, 22),
      gen_pair(Family::TouchingHoles, 4, 23, Family::Star, 5, 24),
      gen_pair(Family::TouchingHoles, 6, 25, Family::TouchingHoles, 4, 26),
      gen_pair(Family::Star, 12, 27, Family::RandomSimple, 15, 28, big),
      gen_pair(Family::Comb, 8, 29, Family::Knife, 6, 30, big),
      gen_pair(Family::Holes, 4, 31, Family::Star, 5, 32, big),
      gen_pair(Family::Star, 40, 33, Family::Star, 6, 34),
      gen_pair(Family::RandomSimple, 250, 39, Family::Star, 3, 40),
      gen_pair(Family::RandomSimple, 150, 35, Family::Comb, 10, 36),
      gen_pair(Family::Knife, 60, 37, Family::Fork, 6, 38),
  };
  // MSUM_ORACLE_RANDOM=N adds N pairs whose families and sizes follow from the seed (printed).
  if (const char* env = std::getenv("MSUM_ORACLE_RANDOM")) {
    const std::uint64_t base = std::getenv("MSUM_ORACLE_SEED") ? std::strtoull(std::getenv("MSUM_ORACLE_SEED"), nullptr, 10) : 1000;
    const std::vector<Family> fams = gen::all_families();
    for (long i = 0; i < std::atol(env); ++i) {
      const std::uint64_t s = base + 2 * static_cast<std::uint64_t>(i);
      out.push_back(gen_pair(fams[s % fams.size()], 3 + static_cast<int>(s % 11), s,
                             fams[(s / fams.size()) % fams.size()], 3 + static_cast<int>((s / 7) % 9), s + 1));
    }
  }
  return out;
}

std::string param_name(const ::testing::TestParamInfo<PairSpec>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(CgalData, CgalOracle, ::testing::ValuesIn(file_pairs()), param_name);
INSTANTIATE_TEST_SUITE_P(Generated, CgalOracle, ::testing::ValuesIn(generated_pairs()), param_name);
// CGAL against itself on the file pairs only (keeps the run short).
INSTANTIATE_TEST_SUITE_P(CgalData, CgalStrategies, ::testing::ValuesIn(file_pairs()), param_name);

}  // namespace
}  // namespace msum::oracle

namespace msum::oracle {
namespace {

TEST(CgalBridge, SquarePlusTriangleIsExact) {
  const CgalPolygon square(std::vector<Ring>{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
  const CgalPolygon triangle(std::vector<Ring>{{{0, 0}, {0, 3}, {3, 0}}});  // clockwise on purpose
  std::cout << "[oracle] CGAL Epeck exact type: " << cgal_exact_type_name() << "\n";
  for (CgalMethod m : all_cgal_methods()) {
    SCOPED_TRACE(to_string(m));
    const CgalSum s = cgal_minkowski_sum(square, triangle, m);
    ASSERT_TRUE(s.ok) << s.error;
    // The hull of the vertex sums.
    const QRegion expected{{{0, 0}, {5, 0}, {5, 2}, {2, 5}, {0, 5}}};
    const RegionDiff d = compare_regions(s.region, expected);
    EXPECT_TRUE(d.equal()) << d.describe("cgal", "expected");
    EXPECT_EQ(area(s.region), mpq_class(41, 2));  // 25 minus the corner triangle of area 9/2
  }
}

}  // namespace
}  // namespace msum::oracle
