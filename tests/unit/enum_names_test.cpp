// SPDX-License-Identifier: Apache-2.0
// Every public enumerator has a name, distinct within its enum, that parses back to it.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "msum/decompose.hpp"
#include "msum/error.hpp"
#include "msum/io.hpp"
#include "msum/kernel.hpp"
#include "msum/polygon.hpp"
#include "msum/sum.hpp"

namespace msum {
namespace {

// Enumerators 0, 1, ... up to the first without a name ("?"): all of a default-numbered enum.
template <class E>
std::vector<E> enumerators() {
  std::vector<E> all;
  for (int i = 0; to_string(static_cast<E>(i)) != "?"; ++i) all.push_back(static_cast<E>(i));
  return all;
}

template <class E, class Parse>
void expect_round_trip(const std::vector<E>& all, Parse parse, std::size_t expected_count) {
  EXPECT_EQ(all.size(), expected_count) << "an enumerator without a name, or a new one this test does not know";
  std::set<std::string> names;
  for (E e : all) {
    const std::string name(to_string(e));
    EXPECT_FALSE(name.empty());
    EXPECT_TRUE(names.insert(name).second) << "duplicate name " << name;
    const auto back = parse(name);
    ASSERT_TRUE(back.has_value()) << name;
    EXPECT_EQ(*back, e) << name;
  }
  EXPECT_FALSE(parse("?").has_value());
  EXPECT_FALSE(parse("").has_value());
  EXPECT_FALSE(parse("no-such-name").has_value());
}

TEST(EnumNames, SumMethod) {
  expect_round_trip(enumerators<SumMethod>(), parse_sum_method, 4);
  EXPECT_EQ(to_string(SumMethod::ReducedConvolution), "reduced-convolution");
}

TEST(EnumNames, UnionMethod) {
  expect_round_trip(enumerators<UnionMethod>(), parse_union_method, 3);
  EXPECT_EQ(to_string(UnionMethod::DivideConquer), "divide-conquer");
}

TEST(EnumNames, ErrorCode) {
  expect_round_trip(enumerators<ErrorCode>(), parse_error_code, 15);
  EXPECT_EQ(to_string(ErrorCode::Blocked), "blocked");
  EXPECT_EQ(to_string(ErrorCode::ResourceLimit), "resource-limit");
  EXPECT_EQ(to_string(ErrorCode::Unsupported), "unsupported");
  EXPECT_EQ(to_string(ErrorCode::Io), "io");
}

TEST(EnumNames, Location) { expect_round_trip(enumerators<Location>(), parse_location, 3); }

TEST(EnumNames, SegmentMeet) { expect_round_trip(enumerators<SegmentMeet>(), parse_segment_meet, 3); }

TEST(EnumNames, Sign) {
  // Numbered -1, 0, 1: listed here.
  expect_round_trip(std::vector<Sign>{Sign::Negative, Sign::Zero, Sign::Positive}, parse_sign, 3);
  EXPECT_EQ(to_string(static_cast<Sign>(2)), "?");
}

TEST(EnumNames, Format) {
  auto parse = [](std::string_view name) -> std::optional<Format> {
    Result<Format> f = parse_format(name);
    if (!f) return std::nullopt;
    return f.value();
  };
  expect_round_trip(enumerators<Format>(), parse, 5);
}

TEST(EnumNames, DecompositionMethod) {
  std::vector<DecompositionMethod> all = all_decomposition_methods();
  all.push_back(DecompositionMethod::None);
  auto parse = [](std::string_view name) -> std::optional<DecompositionMethod> {
    Result<DecompositionMethod> m = parse_decomposition_method(name);
    if (!m) return std::nullopt;
    return m.value();
  };
  // None is the last enumerator (to_string throws past it, a bug to ask).
  expect_round_trip(all, parse, static_cast<std::size_t>(DecompositionMethod::None) + 1);
}

}  // namespace
}  // namespace msum
