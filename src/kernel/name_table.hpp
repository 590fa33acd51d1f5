// SPDX-License-Identifier: Apache-2.0
// NameTable: one array of {enumerator, name} pairs gives a public enum its to_string and parse.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace msum::detail {

template <class E, std::size_t N>
struct NameTable {
  std::array<std::pair<E, std::string_view>, N> entries;

  /// The enumerator's name; "?" for a value outside the enumeration.
  constexpr std::string_view name(E value) const {
    for (const auto& [e, n] : entries)
      if (e == value) return n;
    return "?";
  }
  constexpr std::optional<E> parse(std::string_view text) const {
    for (const auto& [e, n] : entries)
      if (n == text) return e;
    return std::nullopt;
  }
};

}  // namespace msum::detail
