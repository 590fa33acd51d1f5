// SPDX-License-Identifier: Apache-2.0
// A JSON document as a small tree that keeps every number's source text, so that readers take
// numbers exactly (nlohmann::json would turn them into doubles).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "msum/error.hpp"

namespace msum::detail {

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

/// "null", "a boolean", "a number", "a string", "an array", "an object" (for messages).
const char* kind_name(Node::Kind k);

/// Parses `text` (nesting at most 256 levels). Errors name `file`: ErrorCode::Syntax for invalid
/// JSON, ErrorCode::OutOfRange for a number beyond double's range (e.g. 1e400). Checks the
/// thread's budget once per value.
Result<Node> parse_json_tree(std::string_view text, const std::string& file);

}  // namespace msum::detail
