// SPDX-License-Identifier: Apache-2.0
// Reader for GeoJSON Polygon, MultiPolygon, Feature and FeatureCollection, with exact numbers.
//
// Coordinates are read exactly from the JSON tree's number texts (io/json_tree.hpp).
#include <vector>

#include "io/json_tree.hpp"
#include "io/read_internal.hpp"

namespace msum::detail {

namespace {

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
  auto root = parse_json_tree(text, file);
  if (!root) return root.error();
  return GeoJsonReader(file, options).read(root.value());
}

}  // namespace msum::detail
