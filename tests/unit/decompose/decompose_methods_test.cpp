// SPDX-License-Identifier: Apache-2.0
// Decomposition method names: the strings `msum decompose --method` takes, both ways.
#include <gtest/gtest.h>

#include "msum/decompose.hpp"

namespace msum {
namespace {

TEST(DecompositionMethodNames, RoundTrip) {
  const std::vector<DecompositionMethod> all = all_decomposition_methods();
  ASSERT_EQ(all.size(), 3u);
  for (DecompositionMethod m : all) {
    Result<DecompositionMethod> parsed = parse_decomposition_method(to_string(m));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(parsed.value(), m);
  }
  EXPECT_EQ(to_string(DecompositionMethod::GreedyConvex), "greedy-convex");
  EXPECT_EQ(to_string(DecompositionMethod::Slab), "slab");
  EXPECT_EQ(to_string(DecompositionMethod::AngleBisector), "angle-bisector");
}

TEST(DecompositionMethodNames, UnknownNameIsUnsupported) {
  for (const char* name : {"", "Slab", "ab", "vertical", "angle_bisector"}) {
    Result<DecompositionMethod> parsed = parse_decomposition_method(name);
    ASSERT_FALSE(parsed.ok()) << name;
    EXPECT_EQ(parsed.error().code, ErrorCode::Unsupported);
    EXPECT_NE(parsed.error().message.find("greedy-convex, slab, angle-bisector"), std::string::npos);
  }
}

TEST(DecompositionOptionsDefaults, AngleBisectorVertical) {
  const DecompositionOptions options;
  EXPECT_EQ(options.method, DecompositionMethod::AngleBisector);
  EXPECT_EQ(options.direction, (Point{0, 1}));
}

}  // namespace
}  // namespace msum
