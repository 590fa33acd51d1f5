// SPDX-License-Identifier: Apache-2.0
// A monotonic stopwatch in milliseconds, for the stage times the CLI reports.
#pragma once

#include <chrono>

namespace msum::cli {

class Stopwatch {
 public:
  double milliseconds() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace msum::cli
