// SPDX-License-Identifier: Apache-2.0
// Reader for WKT POLYGON and MULTIPOLYGON (2D), with exact decimal coordinates; also POINT and a
// LINESTRING of two points, the operands without interior of a sum (a point or a rod).
//
// Grammar (keywords case-insensitive, an optional EWKT "SRID=n;" prefix is skipped):
//   geometry := POLYGON body | MULTIPOLYGON ( EMPTY | '(' body {',' body} ')' )
//             | POINT '(' x y ')' | LINESTRING '(' x y ',' x y ')'
//   body     := EMPTY | '(' ring {',' ring} ')'
//   ring     := EMPTY | '(' x y {',' x y} ')'      -- closed: the last vertex repeats the first
// A ring that is not closed is closed here, with a note, rather than rejected: other readers are
// lenient the same way, and the intent is plain.
#include <cctype>
#include <vector>

#include "io/read_internal.hpp"

namespace msum::detail {

namespace {

struct Token {
  std::string_view text;  // "(", ")", ",", or a word (keyword or number)
  std::size_t line = 0, column = 0;
};

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> out;
  std::size_t line = 1, line_start = 0, i = 0;
  auto is_punct = [](char c) { return c == '(' || c == ')' || c == ','; };
  while (i < text.size()) {
    char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (c == '\n') {
        ++line;
        line_start = i + 1;
      }
      ++i;
      continue;
    }
    std::size_t start = i;
    if (is_punct(c)) {
      ++i;
    } else {
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && !is_punct(text[i])) ++i;
    }
    out.push_back({text.substr(start, i - start), line, start - line_start + 1});
  }
  return out;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

class WktReader {
 public:
  WktReader(std::vector<Token> tokens, const std::string& file) : tokens_(std::move(tokens)), file_(file) {}

  Result<ParsedInput> read() {
    out_.file = file_;
    out_.format = ".wkt";
    ParsedInput& out = out_;
    if (at_end()) return fail("file is empty: expected POLYGON or MULTIPOLYGON");
    std::string kind = upper(tokens_[pos_].text);
    if (kind != "POLYGON" && kind != "MULTIPOLYGON" && kind != "POINT" && kind != "LINESTRING") {
      return fail("expected POLYGON or MULTIPOLYGON (or POINT, or a LINESTRING of two points), found '" +
                  std::string(tokens_[pos_].text) + "' " + where());
    }
    ++pos_;
    if (!at_end()) {
      std::string dim = upper(tokens_[pos_].text);
      if (dim == "Z" || dim == "M" || dim == "ZM") {
        return fail("only 2D coordinates are supported, found " + kind + " " + dim + " " + where());
      }
    }
    if (kind == "POINT" || kind == "LINESTRING") {
      if (take_empty()) return fail("the geometry is EMPTY: no point to read", -1, -1, -1, ErrorCode::EmptyRing);
      RatRing points;
      if (auto e = read_coordinates(0, 0, points)) return *e;
      const std::size_t want = kind == "POINT" ? 1 : 2;
      if (points.size() != want) {
        return fail(kind == "POINT" ? "a POINT has exactly one position"
                                    : "a LINESTRING operand is a segment: exactly two points, found " +
                                          std::to_string(points.size()),
                    -1, -1, -1, ErrorCode::Unsupported);
      }
      if (!at_end()) return fail("unexpected '" + std::string(tokens_[pos_].text) + "' after the geometry " + where());
      out.points = std::move(points);
      return std::move(out_);
    }
    if (kind == "POLYGON") {
      std::vector<RatRing> rings;
      if (auto e = read_body(0, rings)) return *e;
      if (!rings.empty()) out.polygons.push_back(std::move(rings));
    } else if (!take_empty()) {
      if (auto e = expect("(", "'(' opening the list of polygons")) return *e;
      for (int p = 0;; ++p) {
        std::vector<RatRing> rings;
        if (auto e = read_body(p, rings)) return *e;
        if (!rings.empty()) out.polygons.push_back(std::move(rings));
        if (take(",")) continue;
        if (auto e = expect(")", "',' or ')' after polygon " + std::to_string(p))) return *e;
        break;
      }
    }
    if (!at_end()) return fail("unexpected '" + std::string(tokens_[pos_].text) + "' after the geometry " + where());
    if (out.polygons.empty()) return fail("the geometry is EMPTY: no polygon to read", -1, -1, -1, ErrorCode::EmptyRing);
    return std::move(out_);
  }

 private:
  bool at_end() const { return pos_ >= tokens_.size(); }

  std::string where() const {
    if (at_end()) return "(at the end of the file)";
    return "(line " + std::to_string(tokens_[pos_].line) + ", column " + std::to_string(tokens_[pos_].column) + ")";
  }

  Error fail(std::string message, int polygon = -1, int ring = -1, int vertex = -1,
             ErrorCode code = ErrorCode::Syntax) const {
    return read_error(file_, std::move(message), polygon, ring, vertex, code);
  }

  bool take(std::string_view t) {
    if (at_end() || tokens_[pos_].text != t) return false;
    ++pos_;
    return true;
  }

  bool take_empty() {
    if (at_end() || upper(tokens_[pos_].text) != "EMPTY") return false;
    ++pos_;
    return true;
  }

  std::optional<Error> expect(std::string_view t, const std::string& what, int polygon = -1, int ring = -1,
                              int vertex = -1) {
    if (take(t)) return std::nullopt;
    std::string found = at_end() ? "the end of the file" : "'" + std::string(tokens_[pos_].text) + "'";
    return fail("expected " + what + ", found " + found + " " + where(), polygon, ring, vertex);
  }

  std::optional<Error> read_body(int polygon, std::vector<RatRing>& rings) {
    if (take_empty()) return std::nullopt;
    if (auto e = expect("(", "'(' opening polygon " + std::to_string(polygon), polygon)) return e;
    for (int r = 0;; ++r) {
      RatRing ring;
      if (auto e = read_ring(polygon, r, ring)) return e;
      rings.push_back(std::move(ring));
      if (take(",")) continue;
      return expect(")", "',' or ')' after ring " + std::to_string(r), polygon, r);
    }
  }

  std::optional<Error> read_ring(int polygon, int r, RatRing& ring) {
    if (take_empty()) return std::nullopt;
    if (auto e = read_coordinates(polygon, r, ring)) return e;
    if (!drop_closing_vertex(ring)) {
      out_.notes.push_back(read_error(file_,
                                      "ring " + std::to_string(r) +
                                          " is not closed (its last vertex does not repeat the first); "
                                          "closed it with an edge from the last vertex back to the first",
                                      polygon, r)
                               .describe());
    }
    return std::nullopt;
  }

  // "( x y {, x y} )" into `ring`.
  std::optional<Error> read_coordinates(int polygon, int r, RatRing& ring) {
    if (auto e = expect("(", "'(' opening ring " + std::to_string(r), polygon, r)) return e;
    for (int v = 0;; ++v) {
      mpq_class xy[2];
      for (int k = 0; k < 2; ++k) {
        const char* axis = k == 0 ? "x" : "y";
        if (at_end() || tokens_[pos_].text == "," || tokens_[pos_].text == ")" || tokens_[pos_].text == "(") {
          std::string found = at_end() ? "the end of the file" : "'" + std::string(tokens_[pos_].text) + "'";
          return fail(std::string("expected the ") + axis + " coordinate of vertex " + std::to_string(v) + ", found " +
                          found + " " + where(),
                      polygon, r, v);
        }
        ExactNumber n = parse_exact_number(tokens_[pos_].text);
        if (!n.value) {
          return fail(std::string("expected the ") + axis + " coordinate of vertex " + std::to_string(v) + ", found '" +
                          token_excerpt(tokens_[pos_].text) + "' (" + n.problem + ") " + where(),
                      polygon, r, v, n.code);
        }
        xy[k] = std::move(*n.value);
        ++pos_;
      }
      ring.emplace_back(std::move(xy[0]), std::move(xy[1]));
      if (take(",")) continue;
      if (!at_end() && tokens_[pos_].text != ")") {
        return fail("expected ',' or ')' after vertex " + std::to_string(v) + ", found '" +
                        std::string(tokens_[pos_].text) + "' " + where() + " (only 2D coordinates are supported)",
                    polygon, r, v);
      }
      if (auto e = expect(")", "')' closing ring " + std::to_string(r), polygon, r)) return e;
      break;
    }
    return std::nullopt;
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  const std::string& file_;
  ParsedInput out_;
};

}  // namespace

Result<ParsedInput> read_wkt(std::string_view text, const std::string& file) {
  // EWKT prefix "SRID=4326;" carries no geometry.
  std::string_view body = text;
  std::size_t first = body.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && upper(body.substr(first, 5)) == "SRID=") {
    std::size_t semi = body.find(';', first);
    if (semi == std::string_view::npos) return read_error(file, "'SRID=' prefix without ';'");
    // Keep line numbers right: blank out the prefix instead of cutting it.
    std::string copy(text);
    for (std::size_t i = first; i <= semi; ++i) copy[i] = ' ';
    return WktReader(tokenize(copy), file).read();
  }
  return WktReader(tokenize(text), file).read();
}

}  // namespace msum::detail
