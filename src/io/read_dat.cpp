// SPDX-License-Identifier: Apache-2.0
// Reader for CGAL's .dat text format: rings as a count and vertices, holes after a hole count.
//
// Tokens are separated by any whitespace. A simple polygon is `n` then n vertices; a polygon
// with holes continues with the hole count h and h rings (h may be absent at the end of the
// file). With a selector K ("FILE:K") the file is read as simple polygons written back to back
// (CGAL's benchmark files hold P then Q) and the K-th is taken. msum's own output (write_dat:
// the polygon count, then each polygon with its hole count) is recognised as well.
#include <algorithm>
#include <cctype>
#include <optional>
#include <vector>

#include "io/read_internal.hpp"
#include "kernel/budget_tick.hpp"

namespace msum::detail {

namespace {

struct Token {
  std::string_view text;
  std::size_t line = 0;  // 1-based
};

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> out;
  std::size_t line = 1, i = 0;
  while (i < text.size()) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (std::isspace(c)) {
      line += c == '\n';
      ++i;
      continue;
    }
    detail::budget_tick();
    std::size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    out.push_back({text.substr(start, i - start), line});
  }
  return out;
}

class DatReader {
 public:
  DatReader(std::string_view text, const std::string& file) : tokens_(tokenize(text)), file_(file) {}

  bool at_end() const { return pos_ >= tokens_.size(); }
  std::size_t pos() const { return pos_; }
  void seek(std::size_t pos) { pos_ = pos; }
  std::size_t remaining() const { return tokens_.size() - pos_; }

  std::string where(std::size_t k) const {
    return "(line " + std::to_string(tokens_[k].line) + ", token " + std::to_string(k + 1) + ")";
  }

  // A non-negative integer count; `what` says what it counts.
  Result<std::size_t> read_count(const std::string& what, int polygon, int ring) {
    if (at_end()) return read_error(file_, "file ends where " + what + " was expected", polygon, ring);
    const Token& t = tokens_[pos_];
    bool digits = !t.text.empty() && t.text.size() <= 15;
    for (char c : t.text) digits = digits && std::isdigit(static_cast<unsigned char>(c));
    if (!digits) {
      return read_error(file_, "expected " + what + " (a non-negative integer), found '" + std::string(t.text) + "' " +
                                   where(pos_),
                        polygon, ring);
    }
    ++pos_;
    return static_cast<std::size_t>(std::stoull(std::string(t.text)));
  }

  Result<mpq_class> read_coordinate(const char* axis, std::size_t vertex, std::size_t n, int polygon, int ring) {
    const int v = static_cast<int>(vertex);
    if (at_end()) {
      return read_error(file_,
                        "file ends after " + std::to_string(vertex) + " of " + std::to_string(n) +
                            " vertices of ring " + std::to_string(ring) + " (expected its " + axis + " coordinate)",
                        polygon, ring, v);
    }
    const Token& t = tokens_[pos_];
    ExactNumber x = parse_exact_number(t.text);
    if (!x.value) {
      return read_error(file_,
                        std::string("expected the ") + axis + " coordinate of vertex " + std::to_string(vertex) +
                            ", found '" + token_excerpt(t.text) + "' (" + x.problem + ") " + where(pos_),
                        polygon, ring, v, x.code);
    }
    ++pos_;
    return std::move(*x.value);
  }

  Result<RatRing> read_ring(int polygon, int ring) {
    std::string what = ring == 0 ? "the vertex count of the outer ring" : "the vertex count of ring " + std::to_string(ring);
    Result<std::size_t> n = read_count(what, polygon, ring);
    if (!n) return n.error();
    RatRing out;
    for (std::size_t v = 0; v < n.value(); ++v) {
      Result<mpq_class> x = read_coordinate("x", v, n.value(), polygon, ring);
      if (!x) return x.error();
      Result<mpq_class> y = read_coordinate("y", v, n.value(), polygon, ring);
      if (!y) return y.error();
      out.emplace_back(std::move(x).value(), std::move(y).value());
    }
    return out;
  }

  // True when the rest of the file is exactly one more ring: a count m >= 1 and 2m tokens.
  bool rest_is_one_ring() const {
    if (at_end()) return false;
    std::string_view t = tokens_[pos_].text;
    if (t.empty() || t.size() > 15) return false;
    for (char c : t) {
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    }
    std::size_t m = std::stoull(std::string(t));
    return m >= 1 && remaining() == 1 + 2 * m;
  }

  const Token& token() const { return tokens_[pos_]; }

 private:
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  const std::string& file_;
};

Result<std::vector<RatRing>> read_polygon_with_holes(DatReader& in) {
  std::vector<RatRing> rings;
  Result<RatRing> outer = in.read_ring(0, 0);
  if (!outer) return outer.error();
  rings.push_back(std::move(outer).value());
  if (in.at_end()) return rings;  // a simple polygon: no hole count
  Result<std::size_t> h = in.read_count("the hole count", 0, -1);
  if (!h) return h.error();
  for (std::size_t k = 1; k <= h.value(); ++k) {
    Result<RatRing> hole = in.read_ring(0, static_cast<int>(k));
    if (!hole) return hole.error();
    rings.push_back(std::move(hole).value());
  }
  return rings;
}

// msum's own .dat output (write_dat): the polygon count K >= 1, then K polygons with holes, each
// with its hole count. Succeeds only when it consumes the whole file.
Result<std::vector<std::vector<RatRing>>> read_polygon_list(DatReader& in) {
  Result<std::size_t> k = in.read_count("the polygon count", -1, -1);
  if (!k) return k.error();
  if (k.value() == 0) return read_error("", "no polygons");
  std::vector<std::vector<RatRing>> polygons;
  for (std::size_t p = 0; p < k.value(); ++p) {
    const int pi = static_cast<int>(p);
    std::vector<RatRing> rings;
    Result<RatRing> outer = in.read_ring(pi, 0);
    if (!outer) return outer.error();
    rings.push_back(std::move(outer).value());
    Result<std::size_t> h = in.read_count("the hole count", pi, -1);
    if (!h) return h.error();
    for (std::size_t r = 1; r <= h.value(); ++r) {
      Result<RatRing> hole = in.read_ring(pi, static_cast<int>(r));
      if (!hole) return hole.error();
      rings.push_back(std::move(hole).value());
    }
    polygons.push_back(std::move(rings));
  }
  if (!in.at_end()) return read_error("", "trailing tokens");
  return polygons;
}

}  // namespace

Result<ParsedInput> read_dat(std::string_view text, const std::string& file, int selector) {
  DatReader in(text, file);
  ParsedInput out;
  out.file = file;
  out.format = ".dat";
  if (in.at_end()) return read_error(file, "file is empty: expected the vertex count of the outer ring");

  if (selector > 0) {
    std::vector<RatRing> polygons;
    while (!in.at_end()) {
      Result<RatRing> ring = in.read_ring(static_cast<int>(polygons.size()), 0);
      if (!ring) {
        Error e = ring.error();
        e.message += " (with the selector :" + std::to_string(selector) +
                     " the file is read as simple polygons written back to back)";
        return e;
      }
      polygons.push_back(std::move(ring).value());
    }
    if (static_cast<std::size_t>(selector) > polygons.size()) {
      return read_error(file,
                        "selector :" + std::to_string(selector) + " asks for polygon " + std::to_string(selector) +
                            " but the file holds " + std::to_string(polygons.size()),
                        -1, -1, -1, ErrorCode::Unsupported);
    }
    out.polygons.push_back({std::move(polygons[static_cast<std::size_t>(selector) - 1])});
    return out;
  }

  // Look ahead: does the rest after the first ring form exactly one more ring?
  Result<RatRing> first = in.read_ring(0, 0);
  if (!first) return first.error();
  const bool two_polygons = in.rest_is_one_ring();
  const std::string hint =
      "; the file looks like two polygons written back to back (as CGAL's benchmark files are): select one with " +
      file + ":1 or " + file + ":2";
  // CGAL's layout (one polygon with holes) is the input format; msum's own output (a polygon
  // count first) is read too. A file that reads both ways is refused rather than guessed.
  in.seek(0);
  Result<std::vector<std::vector<RatRing>>> list = read_polygon_list(in);
  in.seek(0);
  Result<std::vector<RatRing>> rings = read_polygon_with_holes(in);
  std::optional<Error> cgal_error;
  if (!rings) {
    cgal_error = rings.error();
    if (two_polygons) cgal_error->message += hint;
  } else if (!in.at_end()) {
    std::string message = "unexpected '" + std::string(in.token().text) + "' after the last ring " +
                          in.where(in.pos()) + ": a .dat file holds one polygon with holes";
    if (two_polygons) message += hint;
    cgal_error = read_error(file, message);
  }
  if (!cgal_error && list) {
    // Both parse. A ring of fewer than three vertices fails validation whatever its coordinates
    // (EmptyRing or TooFewVertices), so a reading with one is not what the file means: msum's
    // output of K polygons reads in CGAL's layout as an outer ring of K vertices, and was refused
    // when the rest happened to parse (tests/fuzz/regress/read_*/dat-output-*). Only a file that
    // could be valid both ways is refused rather than guessed.
    const auto possible = [](const std::vector<RatRing>& polygon) {
      return std::all_of(polygon.begin(), polygon.end(), [](const RatRing& r) { return r.size() >= 3; });
    };
    const bool cgal_possible = possible(rings.value());
    const bool list_possible = std::all_of(list.value().begin(), list.value().end(), possible);
    if (cgal_possible == list_possible) {
      return read_error(file, "ambiguous: the file reads both as one polygon with holes (CGAL's layout) and as a "
                              "count of polygons followed by them (msum's output)");
    }
    if (!cgal_possible) {
      out.polygons = std::move(list).value();
      return out;
    }
  }
  if (!cgal_error) {
    out.polygons.push_back(std::move(rings).value());
    return out;
  }
  if (list) {
    out.polygons = std::move(list).value();
    return out;
  }
  return *cgal_error;
}

}  // namespace msum::detail
