// SPDX-License-Identifier: Apache-2.0
// Names of the sum module's public enums (SumMethod, UnionMethod), as the CLI takes them.
#include "kernel/name_table.hpp"
#include "msum/sum.hpp"

namespace msum {

namespace {
constexpr detail::NameTable<SumMethod, 4> kSumMethods{{{
    {SumMethod::Auto, "auto"},
    {SumMethod::Decomposition, "decomposition"},
    {SumMethod::ReducedConvolution, "reduced-convolution"},
    {SumMethod::FullConvolution, "full-convolution"},
}}};
constexpr detail::NameTable<UnionMethod, 3> kUnionMethods{{{
    {UnionMethod::Arrangement, "arrangement"},
    {UnionMethod::Incremental, "incremental"},
    {UnionMethod::DivideConquer, "divide-conquer"},
}}};
}  // namespace

std::string_view to_string(SumMethod method) { return kSumMethods.name(method); }
std::optional<SumMethod> parse_sum_method(std::string_view name) { return kSumMethods.parse(name); }
std::string_view to_string(UnionMethod method) { return kUnionMethods.name(method); }
std::optional<UnionMethod> parse_union_method(std::string_view name) { return kUnionMethods.parse(name); }

}  // namespace msum
