// SPDX-License-Identifier: Apache-2.0
// Reader for GeoJSON Polygon, MultiPolygon, Feature and FeatureCollection, with exact numbers.
//
// nlohmann::json would turn coordinates into doubles, so a SAX handler builds a small tree of
// its own that keeps every number's source text; coordinates are then read exactly from it.
#include <nlohmann/json.hpp>

#include <vector>

#include "io/read_internal.hpp"
#include "kernel/budget_tick.hpp"

namespace msum::detail {

namespace {

struct Node {
  enum class Kind { Null, Bool, Number, String, Array, Object } kind = Kind::Null;
  std::string text;  // a number's source text, or a string's value
  std::vector<Node> items;                          // Array
  // Object: keys[i] names values[i]. Two vectors, not one of std::pair<std::string, Node>: a pair
  // of an incomplete type is not allowed (clang 14 with libstdc++ 12 rejects it), a vector is.
  std::vector<std::string> keys;
  std::vector<Node> values;

  const Node* member(std::string_view key) const {
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] == key) return &values[i];
    }
    return nullptr;
  }
};

const char* kind_name(Node::Kind k) {
  switch (k) {
    case Node::Kind::Null: return "null";
    case Node::Kind::Bool: return "a boolean";
    case Node::Kind::Number: return "a number";
    case Node::Kind::String: return "a string";
    case Node::Kind::Array: return "an array";
    case Node::Kind::Object: return "an object";
  }
  return "?";
}

// Builds the tree; numbers keep their text (number_float receives the lexeme).
class TreeBuilder : public nlohmann::json_sax<nlohmann::json> {
 public:
  Node root;
  std::string error;

  bool null() override { return add(Node::Kind::Null, {}); }
  bool boolean(bool v) override { return add(Node::Kind::Bool, v ? "true" : "false"); }
  bool number_integer(number_integer_t v) override { return add(Node::Kind::Number, std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return add(Node::Kind::Number, std::to_string(v)); }
  bool number_float(number_float_t, const string_t& s) override { return add(Node::Kind::Number, s); }
  bool string(string_t& v) override { return add(Node::Kind::String, v); }
  bool binary(binary_t&) override { return add(Node::Kind::Null, {}); }
  bool start_object(std::size_t) override { return open(Node::Kind::Object); }
  bool key(string_t& k) override {
    key_ = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(Node::Kind::Array); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
    error = std::string(e.what()) + " (byte " + std::to_string(position) + ")";
    number_overflow = e.id == 406;  // out_of_range.406: a number beyond double's range, e.g. 1e400
    return false;
  }
  bool number_overflow = false;

 private:
  Node* place() {
    if (stack_.empty()) return &root;
    Node* top = stack_.back();
    if (top->kind == Node::Kind::Array) {
      top->items.emplace_back();
      return &top->items.back();
    }
    top->keys.push_back(key_);
    top->values.emplace_back();
    return &top->values.back();
  }
  bool add(Node::Kind kind, std::string text) {
    detail::budget_tick();  // may throw LimitExceeded through the parser, which unwinds cleanly
    Node* n = place();
    n->kind = kind;
    n->text = std::move(text);
    return true;
  }
  // Only the innermost open container grows, so pointers to the open ones stay valid.
  // GeoJSON needs about eight levels; the cap keeps the recursive tree (and its destructor) shallow.
  static constexpr std::size_t kMaxDepth = 256;
  bool open(Node::Kind kind) {
    if (stack_.size() >= kMaxDepth) {
      error = "nesting deeper than " + std::to_string(kMaxDepth) + " levels";
      return false;
    }
    Node* n = place();
    n->kind = kind;
    stack_.push_back(n);
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  std::vector<Node*> stack_;
  std::string key_;
};

class GeoJsonReader {
 public:
  GeoJsonReader(const std::string& file, const ParseOptions& options) : file_(file), options_(options) {}

  Result<ParsedInput> read(const Node& root) {
    ParsedInput out;
    out.file = file_;
    out.format = ".geojson";
    if (auto e = read_object(root, "$", out)) return *e;
    if (out.polygons.empty() && out.points.empty()) return fail("no polygon in the file", -1, -1, -1, ErrorCode::EmptyRing);
    return out;
  }

 private:
  Error fail(std::string message, int polygon = -1, int ring = -1, int vertex = -1,
             ErrorCode code = ErrorCode::Syntax) const {
    return read_error(file_, std::move(message), polygon, ring, vertex, code);
  }

  std::optional<Error> expect(const Node* n, Node::Kind kind, const std::string& path, int polygon = -1,
                              int ring = -1, int vertex = -1) const {
    if (!n) return fail("missing " + path, polygon, ring, vertex);
    if (n->kind != kind) {
      return fail("expected " + std::string(kind_name(kind)) + " at " + path + ", found " + kind_name(n->kind),
                  polygon, ring, vertex);
    }
    return std::nullopt;
  }

  std::optional<Error> read_object(const Node& n, const std::string& path, ParsedInput& out) {
    if (auto e = expect(&n, Node::Kind::Object, path)) return e;
    const Node* type = n.member("type");
    if (auto e = expect(type, Node::Kind::String, path + ".type")) return e;
    const std::string& t = type->text;
    if (t == "FeatureCollection") {
      const Node* features = n.member("features");
      if (auto e = expect(features, Node::Kind::Array, path + ".features")) return e;
      std::size_t k = static_cast<std::size_t>(options_.feature);
      if (options_.feature < 0 || k >= features->items.size()) {
        const std::size_t n = features->items.size();
        return fail("feature " + std::to_string(options_.feature) + " was asked for, but the collection has " +
                        std::to_string(n) + (n == 1 ? " feature" : " features"),
                    -1, -1, -1, ErrorCode::Unsupported);
      }
      const Node& f = features->items[k];
      std::string fpath = path + ".features[" + std::to_string(k) + "]";
      if (auto e = expect(&f, Node::Kind::Object, fpath)) return e;
      const Node* ft = f.member("type");
      if (!ft || ft->kind != Node::Kind::String || ft->text != "Feature") {
        return fail("expected a Feature at " + fpath);
      }
      return read_object(f, fpath, out);
    }
    if (t == "Feature") {
      const Node* g = n.member("geometry");
      if (!g || g->kind == Node::Kind::Null) return fail(path + " has no geometry");
      return read_object(*g, path + ".geometry", out);
    }
    if (t == "Polygon" || t == "MultiPolygon") {
      const Node* c = n.member("coordinates");
      std::string cpath = path + ".coordinates";
      if (auto e = expect(c, Node::Kind::Array, cpath)) return e;
      if (t == "Polygon") return read_polygon(*c, cpath, out);
      for (std::size_t p = 0; p < c->items.size(); ++p) {
        if (auto e = read_polygon(c->items[p], cpath + "[" + std::to_string(p) + "]", out)) return e;
      }
      return std::nullopt;
    }
    if (t == "Point" || t == "LineString") {
      // An operand without interior: a point, or a segment given by two positions.
      const Node* c = n.member("coordinates");
      std::string cpath = path + ".coordinates";
      if (auto e = expect(c, Node::Kind::Array, cpath)) return e;
      if (t == "Point") {
        RatPoint q;
        if (auto e = read_position(*c, cpath, -1, -1, -1, q)) return e;
        out.points.push_back(std::move(q));
        return std::nullopt;
      }
      if (c->items.size() != 2) {
        return fail("a LineString operand is a segment: exactly two positions at " + cpath + ", found " +
                        std::to_string(c->items.size()),
                    -1, -1, -1, ErrorCode::Unsupported);
      }
      for (std::size_t v = 0; v < 2; ++v) {
        RatPoint q;
        if (auto e = read_position(c->items[v], cpath + "[" + std::to_string(v) + "]", -1, -1, static_cast<int>(v), q)) return e;
        out.points.push_back(std::move(q));
      }
      return std::nullopt;
    }
    return fail("geometry type '" + t + "' at " + path +
                " is not supported (Polygon or MultiPolygon; Point or a two-position LineString as an operand without interior)");
  }

  // A position [x, y] (a third coordinate, altitude, is ignored), read exactly.
  std::optional<Error> read_position(const Node& pos, const std::string& vpath, int p, int ri, int vi, RatPoint& out) {
    if (auto e = expect(&pos, Node::Kind::Array, vpath, p, ri, vi)) return e;
    if (pos.items.size() < 2) return fail("position " + vpath + " has fewer than two coordinates", p, ri, vi);
    mpq_class xy[2];
    for (int k = 0; k < 2; ++k) {
      const Node& c = pos.items[static_cast<std::size_t>(k)];
      std::string cpath = vpath + "[" + std::to_string(k) + "]";
      if (auto e = expect(&c, Node::Kind::Number, cpath, p, ri, vi)) return e;
      ExactNumber x = parse_exact_number(c.text);
      if (!x.value) return fail("number '" + token_excerpt(c.text) + "' at " + cpath + ": " + x.problem, p, ri, vi, x.code);
      xy[k] = std::move(*x.value);
    }
    out = RatPoint(std::move(xy[0]), std::move(xy[1]));
    return std::nullopt;
  }

  std::optional<Error> read_polygon(const Node& n, const std::string& path, ParsedInput& out) {
    const int p = static_cast<int>(out.polygons.size());
    if (auto e = expect(&n, Node::Kind::Array, path, p)) return e;
    std::vector<RatRing> rings;
    for (std::size_t r = 0; r < n.items.size(); ++r) {
      const int ri = static_cast<int>(r);
      const Node& ring = n.items[r];
      std::string rpath = path + "[" + std::to_string(r) + "]";
      if (auto e = expect(&ring, Node::Kind::Array, rpath, p, ri)) return e;
      RatRing out_ring;
      for (std::size_t v = 0; v < ring.items.size(); ++v) {
        const int vi = static_cast<int>(v);
        RatPoint q;
        if (auto e = read_position(ring.items[v], rpath + "[" + std::to_string(v) + "]", p, ri, vi, q)) return e;
        out_ring.push_back(std::move(q));
      }
      if (!drop_closing_vertex(out_ring)) {
        return fail("ring " + rpath + " is not closed: its last position must repeat the first", p, ri,
                    static_cast<int>(out_ring.size()) - 1);
      }
      rings.push_back(std::move(out_ring));
    }
    if (rings.empty()) return fail("polygon " + path + " has no rings", p, -1, -1, ErrorCode::EmptyRing);
    out.polygons.push_back(std::move(rings));
    return std::nullopt;
  }

  const std::string& file_;
  const ParseOptions& options_;
};

}  // namespace

Result<ParsedInput> read_geojson(std::string_view text, const std::string& file, const ParseOptions& options) {
  TreeBuilder tree;
  bool ok = nlohmann::json::sax_parse(text.data(), text.data() + text.size(), &tree);
  if (!ok && tree.number_overflow) {
    return read_error(file, "a number is too large for the exact coordinate range: " + tree.error, -1, -1, -1,
                      ErrorCode::OutOfRange);
  }
  if (!ok) return read_error(file, "invalid JSON: " + tree.error);
  return GeoJsonReader(file, options).read(tree.root);
}

}  // namespace msum::detail
