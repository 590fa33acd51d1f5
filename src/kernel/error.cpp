// SPDX-License-Identifier: Apache-2.0
// Names of error codes, the "file: polygon P, ring R, vertex V: message" form, InternalError (kernel: MSUM_CHECK throws it).
#include "kernel/name_table.hpp"
#include "msum/error.hpp"

namespace msum {

namespace {
constexpr detail::NameTable<ErrorCode, 15> kCodes{{{
    {ErrorCode::Syntax, "syntax"},
    {ErrorCode::EmptyRing, "empty-ring"},
    {ErrorCode::TooFewVertices, "too-few-vertices"},
    {ErrorCode::RepeatedVertex, "repeated-vertex"},
    {ErrorCode::ZeroLengthEdge, "zero-length-edge"},
    {ErrorCode::ZeroArea, "zero-area"},
    {ErrorCode::SelfIntersection, "self-intersection"},
    {ErrorCode::HoleOutside, "hole-outside"},
    {ErrorCode::HoleCrossing, "hole-crossing"},
    {ErrorCode::OutOfRange, "out-of-range"},
    {ErrorCode::Inexact, "inexact"},
    {ErrorCode::Unsupported, "unsupported"},
    {ErrorCode::Io, "io"},
    {ErrorCode::ResourceLimit, "resource-limit"},
    {ErrorCode::Blocked, "blocked"},
}}};
}  // namespace

std::string_view to_string(ErrorCode code) { return kCodes.name(code); }
std::optional<ErrorCode> parse_error_code(std::string_view name) { return kCodes.parse(name); }

std::string Error::describe() const {
  std::string place;
  auto add = [&](const char* what, int index) {
    if (index < 0) return;
    if (!place.empty()) place += ", ";
    place += what;
    place += std::to_string(index);
  };
  add("polygon ", polygon);
  add("ring ", ring);
  add("vertex ", vertex);
  std::string out = file;
  if (!place.empty()) out += out.empty() ? place : ": " + place;
  if (!out.empty()) out += ": ";
  return out + message;
}

InternalError::InternalError(const std::string& what, SourceLocation where)
    : std::logic_error(what + " (" + where.file_name() + ":" + std::to_string(where.line()) + " in " +
                       where.function_name() + "; this is a bug in msum)") {}

}  // namespace msum
