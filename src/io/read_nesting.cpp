// SPDX-License-Identifier: Apache-2.0
// Reader for ESICUP strip-packing instances (the JSON of nesting libraries), with exact numbers.
//
// {"name", "items": [{"id", "demand", "allowed_orientations": [degrees], "shape": {"type":
// "simple_polygon", "data": [[x, y], ...]}}], "strip_height"}; older files spell the keys in
// PascalCase ("Name", "Items", "Demand", "AllowedOrientations", "Shape": {"Type", "Data"},
// "Strip": {"Height"}), and both are read. A closing vertex that repeats the first is dropped;
// the first vertex is the item's reference point.
#include "io/json_tree.hpp"
#include "io/read_internal.hpp"
#include "msum/nesting.hpp"

namespace msum {

namespace {

using detail::Node;

// The member named `snake` or `pascal`.
const Node* member(const Node& n, std::string_view snake, std::string_view pascal) {
  if (const Node* m = n.member(snake)) return m;
  return n.member(pascal);
}

class NestingReader {
 public:
  explicit NestingReader(const std::string& file) : file_(file) {}

  Result<NestingInstance> read(const Node& root) {
    NestingInstance out;
    if (root.kind != Node::Kind::Object) return fail("expected an object at $");
    if (const Node* name = member(root, "name", "Name"); name && name->kind == Node::Kind::String) out.name = name->text;
    const Node* items = member(root, "items", "Items");
    if (!items || items->kind != Node::Kind::Array) return fail("missing $.items: an array of items");
    if (items->items.empty()) return fail("the instance has no items ($.items is empty)");
    for (std::size_t i = 0; i < items->items.size(); ++i) {
      auto item = read_item(items->items[i], "$.items[" + std::to_string(i) + "]", static_cast<int>(i));
      if (!item) return item.error();
      out.items.push_back(std::move(item).value());
    }
    const Node* height = member(root, "strip_height", "StripHeight");
    if (!height) {
      if (const Node* strip = member(root, "strip", "Strip"); strip && strip->kind == Node::Kind::Object) {
        height = member(*strip, "height", "Height");
      }
    }
    if (height) {
      auto h = number(*height, "$.strip_height", -1);
      if (!h) return h.error();
      if (sgn(h.value()) <= 0) return fail("the strip height must be positive", -1, ErrorCode::Unsupported);
      out.strip_height = h.value();
    }
    return out;
  }

 private:
  Error fail(std::string message, int polygon = -1, ErrorCode code = ErrorCode::Syntax, int vertex = -1) const {
    return detail::read_error(file_, std::move(message), polygon, -1, vertex, code);
  }

  Result<mpq_class> number(const Node& n, const std::string& path, int polygon, int vertex = -1) const {
    if (n.kind != Node::Kind::Number) {
      return fail("expected a number at " + path + ", found " + detail::kind_name(n.kind), polygon, ErrorCode::Syntax, vertex);
    }
    detail::ExactNumber x = detail::parse_exact_number(n.text);
    if (!x.value) return fail("number '" + detail::token_excerpt(n.text) + "' at " + path + ": " + x.problem, polygon, x.code, vertex);
    return std::move(*x.value);
  }

  Result<NestingItem> read_item(const Node& n, const std::string& path, int index) const {
    NestingItem item;
    if (n.kind != Node::Kind::Object) return fail("expected an object at " + path, index);
    const Node* id = member(n, "id", "Id");
    item.id = id && (id->kind == Node::Kind::Number || id->kind == Node::Kind::String) ? id->text : std::to_string(index);
    if (const Node* demand = member(n, "demand", "Demand")) {
      auto d = number(*demand, path + ".demand", index);
      if (!d) return d.error();
      if (d.value().get_den() != 1 || sgn(d.value()) < 0 || d.value() > 1000000) {
        return fail("the demand at " + path + ".demand must be a whole number from 0 to 10^6", index);
      }
      item.demand = d.value().get_num().get_si();
    }
    const Node* orientations = member(n, "allowed_orientations", "AllowedOrientations");
    if (!orientations) {
      item.orientations.push_back(0);
    } else {
      if (orientations->kind != Node::Kind::Array) return fail("expected an array of degrees at " + path + ".allowed_orientations", index);
      for (std::size_t k = 0; k < orientations->items.size(); ++k) {
        const std::string opath = path + ".allowed_orientations[" + std::to_string(k) + "]";
        const Node& o = orientations->items[k];
        if (o.kind != Node::Kind::Number) {
          return fail("unknown orientation value at " + opath + ": expected a number of degrees, found " +
                          (o.kind == Node::Kind::String ? "\"" + o.text + "\"" : std::string(detail::kind_name(o.kind))),
                      index);
        }
        auto deg = number(o, opath, index);
        if (!deg) return deg.error();
        item.orientations.push_back(deg.value());
      }
      if (item.orientations.empty()) return fail("no allowed orientation at " + path + ".allowed_orientations", index);
    }
    const Node* shape = member(n, "shape", "Shape");
    if (!shape || shape->kind != Node::Kind::Object) return fail("missing " + path + ".shape", index);
    const Node* type = member(*shape, "type", "Type");
    if (!type || type->kind != Node::Kind::String) {
      return fail("missing " + path + ".shape.type (\"simple_polygon\")", index);
    }
    if (type->text != "simple_polygon") {
      return fail(path + ".shape is a '" + type->text + "'; msum reads simple_polygon shapes", index, ErrorCode::Unsupported);
    }
    const Node* data = member(*shape, "data", "Data");
    if (!data || data->kind != Node::Kind::Array) return fail("missing " + path + ".shape.data: an array of [x, y]", index);
    RatRing ring;
    for (std::size_t v = 0; v < data->items.size(); ++v) {
      const std::string vpath = path + ".shape.data[" + std::to_string(v) + "]";
      const Node& p = data->items[v];
      const int vi = static_cast<int>(v);
      if (p.kind != Node::Kind::Array || p.items.size() != 2) return fail("expected [x, y] at " + vpath, index, ErrorCode::Syntax, vi);
      auto x = number(p.items[0], vpath + "[0]", index, vi);
      if (!x) return x.error();
      auto y = number(p.items[1], vpath + "[1]", index, vi);
      if (!y) return y.error();
      ring.emplace_back(std::move(x).value(), std::move(y).value());
    }
    if (ring.size() > 3 && ring.front() == ring.back()) ring.pop_back();
    std::vector<RatRing> rings{std::move(ring)};
    auto valid = from_rat_rings(std::move(rings));
    if (!valid) {
      Error e = valid.error();
      e.file = file_;
      e.polygon = index;
      e.ring = -1;
      e.message = "item " + item.id + ": " + e.message;
      return e;
    }
    item.shape = std::move(valid.value().outer);
    return item;
  }

  const std::string& file_;
};

}  // namespace

Result<NestingInstance> parse_nesting_text(std::string_view text, const std::string& file_name) {
  auto root = detail::parse_json_tree(text, file_name);
  if (!root) return root.error();
  return NestingReader(file_name).read(root.value());
}

Result<NestingInstance> parse_nesting_file(const std::string& path) {
  auto text = detail::read_whole_file(path);
  if (!text) return text.error();
  return parse_nesting_text(text.value(), path);
}

}  // namespace msum
