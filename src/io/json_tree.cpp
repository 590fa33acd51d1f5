// SPDX-License-Identifier: Apache-2.0
// The JSON tree of io/json_tree.hpp, built by a SAX handler of nlohmann::json.
#include "io/json_tree.hpp"

#include <nlohmann/json.hpp>

#include "io/read_internal.hpp"
#include "kernel/budget_tick.hpp"

namespace msum::detail {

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

namespace {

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

}  // namespace

Result<Node> parse_json_tree(std::string_view text, const std::string& file) {
  TreeBuilder tree;
  bool ok = nlohmann::json::sax_parse(text.data(), text.data() + text.size(), &tree);
  if (!ok && tree.number_overflow) {
    return read_error(file, "a number is too large for the exact coordinate range: " + tree.error, -1, -1, -1,
                      ErrorCode::OutOfRange);
  }
  if (!ok) return read_error(file, "invalid JSON: " + tree.error);
  return std::move(tree.root);
}

}  // namespace msum::detail
