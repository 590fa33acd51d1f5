// SPDX-License-Identifier: Apache-2.0
// Names of the kernel's public enums (Sign, SegmentMeet).
#include "kernel/name_table.hpp"
#include "msum/kernel.hpp"

namespace msum {

namespace {
constexpr detail::NameTable<Sign, 3> kSigns{{{
    {Sign::Negative, "negative"},
    {Sign::Zero, "zero"},
    {Sign::Positive, "positive"},
}}};
constexpr detail::NameTable<SegmentMeet, 3> kMeets{{{
    {SegmentMeet::Disjoint, "disjoint"},
    {SegmentMeet::Point, "point"},
    {SegmentMeet::Overlap, "overlap"},
}}};
}  // namespace

std::string_view to_string(Sign s) { return kSigns.name(s); }
std::optional<Sign> parse_sign(std::string_view name) { return kSigns.parse(name); }
std::string_view to_string(SegmentMeet meet) { return kMeets.name(meet); }
std::optional<SegmentMeet> parse_segment_meet(std::string_view name) { return kMeets.parse(name); }

}  // namespace msum
