// SPDX-License-Identifier: Apache-2.0
// Names of error codes, the "file: polygon P, ring R, vertex V: message" form, InternalError (kernel: MSUM_CHECK throws it).
#include "msum/error.hpp"

namespace msum {

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::Syntax: return "syntax";
    case ErrorCode::EmptyRing: return "empty-ring";
    case ErrorCode::TooFewVertices: return "too-few-vertices";
    case ErrorCode::RepeatedVertex: return "repeated-vertex";
    case ErrorCode::ZeroLengthEdge: return "zero-length-edge";
    case ErrorCode::ZeroArea: return "zero-area";
    case ErrorCode::SelfIntersection: return "self-intersection";
    case ErrorCode::HoleOutside: return "hole-outside";
    case ErrorCode::HoleCrossing: return "hole-crossing";
    case ErrorCode::OutOfRange: return "out-of-range";
    case ErrorCode::Inexact: return "inexact";
    case ErrorCode::Unsupported: return "unsupported";
    case ErrorCode::Io: return "io";
  }
  return "unknown";
}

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

InternalError::InternalError(const std::string& what, std::source_location where)
    : std::logic_error(what + " (" + where.file_name() + ":" + std::to_string(where.line()) + " in " +
                       where.function_name() + "; this is a bug in msum)") {}

}  // namespace msum
