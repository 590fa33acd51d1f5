// SPDX-License-Identifier: Apache-2.0
// Formats the human summary of a sum: inputs, method, sizes, exact area and stage times.
#include "summary.hpp"

#include <cstdio>

#include "method_options.hpp"

namespace msum::cli {

namespace {

std::string ms(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string describe_input(const InputMapping& m, std::size_t i) {
  const std::size_t polygons = m.path == SumPath::Grid ? m.sets[i].polygons().size() : m.exact[i].size();
  return count(polygons, "polygon", "polygons") + ", " + count(input_vertex_count(m, i), "vertex", "vertices") +
         ", " + count(input_hole_count(m, i), "hole", "holes");
}

// The method asked for and, for auto, the one that ran ("auto: reduced-convolution").
std::string describe_method(const SumOptions& o, const SumStats& st) {
  std::string text(to_string(o.method));
  if (o.method == SumMethod::Auto) text += ": " + std::string(to_string(st.method_run));
  if (st.method_run != SumMethod::Decomposition) return text;
  text += " (P: " + std::string(msum::to_string(st.decomposition_p_run)) +
          ", Q: " + std::string(msum::to_string(st.decomposition_q_run)) + "; union: " + std::string(to_string(o.union_method)) + ")";
  return text;
}

std::size_t output_holes(const std::vector<RatPolygonWithHoles>& polygons) {
  std::size_t n = 0;
  for (const RatPolygonWithHoles& p : polygons) n += p.holes.size();
  return n;
}

std::size_t output_vertices(const std::vector<RatPolygonWithHoles>& polygons) {
  std::size_t n = 0;
  for (const RatPolygonWithHoles& p : polygons) {
    n += p.outer.size();
    for (const RatRing& h : p.holes) n += h.size();
  }
  return n;
}

// Input i of a sum with a point or segment operand.
std::string describe_input(const PointOrSegmentInputs& in, std::size_t i) {
  if (i == in.operand_input) {
    const PointOrSegment& q = in.operand;
    return q.is_point() ? "the point " + to_exact_string(q.a.x()) + " " + to_exact_string(q.a.y())
                        : "the segment " + to_exact_string(q.a.x()) + " " + to_exact_string(q.a.y()) + " to " +
                              to_exact_string(q.b.x()) + " " + to_exact_string(q.b.y());
  }
  return count(in.polygons.size(), "polygon", "polygons") + ", " +
         count(output_vertices(in.polygons), "vertex", "vertices") + ", " + count(output_holes(in.polygons), "hole", "holes");
}

/// 2700 -> "2,700".
std::string with_thousands(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string digit_count(const mpz_class& v) {
  std::size_t n = mpz_class(abs(v)).get_str().size();
  return with_thousands(n) + (n == 1 ? " digit" : " digits");
}

}  // namespace

std::string describe_area(const mpq_class& area, bool exact) {
  std::string text = to_exact_string(area);
  if (exact || text.size() <= kMaxSummaryAreaChars) return text + " = " + to_double_string(area);
  mpq_class a(area);
  a.canonicalize();
  std::string size = a.get_den() == 1 ? "an integer of " + digit_count(a.get_num())
                                      : "p/q of " + digit_count(a.get_num()) + " / " + digit_count(a.get_den());
  return to_double_string(area) + " (exact: " + size + "; --exact-area prints it)";
}

void print_summary(std::ostream& out, const SumSummary& s) {
  const SumStats& st = *s.stats;
  const auto& polygons = *s.output;
  const char* names[] = {"P", "Q"};
  const std::optional<PointOrSegmentInputs>& degenerate = s.inputs->point_or_segment;
  for (std::size_t i = 0; i < s.specs.size() && i < 2; ++i) {
    out << "  " << names[i] << "            " << s.specs[i] << ": "
        << (degenerate ? describe_input(*degenerate, i) : describe_input(s.inputs->mapping, i)) << '\n';
  }
  const InputMapping& m = s.inputs->mapping;
  if (degenerate) {
    out << "  grid         "
        << (st.path == SumPath::Grid ? "one of the sum's own for a point or segment operand (exact; mapped back)"
                                     : "none: a point or segment operand on the exact rational path")
        << '\n';
  } else if (m.path == SumPath::Grid) {
    out << "  grid         scale 10^" << m.grid.scale_exponent << (m.grid.snapped ? ", snapped" : ", exact")
        << (m.translated() ? ", translated" : "") << '\n';
  } else {
    out << "  grid         none: exact rational path\n";
  }
  if (st.path == SumPath::Rational && !degenerate) {
    out << "  path         rational (slab pieces of its own; decomposition options ignored)\n";
  }
  out << "  method       " << describe_method(*s.options, st) << '\n';
  if (st.method_run == SumMethod::Decomposition) {
    out << "  pieces       P " << st.pieces_p << ", Q " << st.pieces_q << "; "
        << count(st.convex_sums, "convex sum", "convex sums") << ", " << count(st.input_segments, "segment", "segments")
        << '\n';
  } else {
    out << "  convolution  " << count(st.input_segments, "segment", "segments") << "; "
        << count(st.collision_tests, "collision test", "collision tests") << '\n';
  }
  if (st.union_merges > 0) {
    // The merging unions cut only where two partial unions meet, and build no faces.
    out << "  merges       " << st.union_merges << "; the largest cut " << count(st.arrangement_vertices, "vertex", "vertices")
        << ", " << count(st.arrangement_edges, "edge", "edges") << '\n';
  } else {
    out << "  arrangement  " << count(st.arrangement_vertices, "vertex", "vertices") << ", "
        << count(st.arrangement_edges, "edge", "edges") << ", " << count(st.arrangement_faces, "face", "faces") << '\n';
  }
  out << "  output       " << count(polygons.size(), "polygon", "polygons") << ", "
      << count(output_vertices(polygons), "vertex", "vertices") << ", "
      << count(output_holes(polygons), "hole", "holes") << '\n';
  if (s.tight) {
    out << "  tight set    " << count(s.tight->points.size(), "point", "points") << ", "
        << count(s.tight->segments.size(), "segment", "segments") << " (placements where Q fits exactly)\n";
  }
  mpq_class a = area(polygons);
  out << "  area         " << describe_area(a, s.exact_area) << '\n';
  if (st.method_run == SumMethod::Decomposition) {
    out << "  time (ms)    read " << ms(s.ms_read) << ", decompose " << ms(st.ms_decompose) << ", convex sums "
        << ms(st.ms_convex_sums) << ", union " << ms(st.ms_union);
  } else {
    out << "  time (ms)    read " << ms(s.ms_read) << ", convolution " << ms(st.ms_convex_sums) << ", arrangement and faces "
        << ms(st.ms_union);
  }
  if (s.tight) out << ", tight set " << ms(st.ms_tight);
  out << ", sum total " << ms(s.ms_sum) << ", write "
      << ms(s.ms_write) << '\n';
  out << "  predicates   " << st.predicates_filtered << " filtered, " << st.predicates_exact << " exact; "
      << count(st.constructions, "construction", "constructions") << '\n';
}

}  // namespace msum::cli
