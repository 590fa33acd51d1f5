// SPDX-License-Identifier: Apache-2.0
// Exit statuses of the msum tool (DESIGN.md) and the mapping from library error codes.
#pragma once

#include <string>

#include "msum/error.hpp"

namespace msum::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 2;          ///< bad arguments, unknown names, unsupported method
inline constexpr int kExitInvalidInput = 3;   ///< syntax error, invalid polygon
inline constexpr int kExitOutOfRange = 4;     ///< coordinate outside the exact range, or inexact
inline constexpr int kExitLimit = 5;          ///< --timeout or --max-memory was reached
inline constexpr int kExitNoInput = 66;       ///< an input file cannot be opened or read (sysexits EX_NOINPUT)
inline constexpr int kExitInternal = 70;      ///< a bug in msum

int exit_code_for(ErrorCode code);

/// Prints "msum: <error.describe()>" on stderr and returns the exit status for its code.
int report(const Error& error);
/// Prints "msum: <message>" on stderr and returns `status`.
int report(int status, const std::string& message);
/// ErrorCode::Unsupported with `message`: a usage error of a command (exit 2), as a library error.
Error usage_error(std::string message);

}  // namespace msum::cli
