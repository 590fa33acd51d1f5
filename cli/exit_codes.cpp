// SPDX-License-Identifier: Apache-2.0
// Maps library error codes to exit statuses and prints error messages.
#include "exit_codes.hpp"

#include <iostream>

namespace msum::cli {

int exit_code_for(ErrorCode code) {
  switch (code) {
    case ErrorCode::Syntax:
    case ErrorCode::EmptyRing:
    case ErrorCode::TooFewVertices:
    case ErrorCode::RepeatedVertex:
    case ErrorCode::ZeroLengthEdge:
    case ErrorCode::ZeroArea:
    case ErrorCode::SelfIntersection:
    case ErrorCode::HoleOutside:
    case ErrorCode::HoleCrossing:
    case ErrorCode::Blocked:
      return kExitInvalidInput;
    case ErrorCode::OutOfRange:
    case ErrorCode::Inexact:
      return kExitOutOfRange;
    case ErrorCode::Unsupported:
      return kExitUsage;
    case ErrorCode::ResourceLimit:
      return kExitLimit;
    case ErrorCode::Io:
      return kExitNoInput;
  }
  return kExitInternal;  // an ErrorCode this switch does not know: a bug
}

int report(const Error& error) { return report(exit_code_for(error.code), error.describe()); }

Error usage_error(std::string message) {
  Error e;
  e.code = ErrorCode::Unsupported;
  e.message = std::move(message);
  return e;
}

int report(int status, const std::string& message) {
  std::cerr << "msum: " << message << '\n';
  return status;
}

}  // namespace msum::cli
