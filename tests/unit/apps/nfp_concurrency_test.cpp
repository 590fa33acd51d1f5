// SPDX-License-Identifier: Apache-2.0
// The NFP workers under ThreadSanitizer (msum_concurrency_tests): the same set from 1 and 3
// threads, a limit reached in a worker (named as the command's) and a throwing progress callback
// both stop every worker.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>

#include "msum/budget.hpp"
#include "msum/io.hpp"
#include "msum/nesting.hpp"

namespace msum {
namespace {

NestingInstance shirts() {
  auto instance = parse_nesting_file(std::string(MSUM_TEST_DATA) + "/esicup/shirts.json");
  EXPECT_TRUE(instance.ok());
  return instance.value();
}

TEST(NfpConcurrency, ThreeWorkersWriteTheBytesOfOne) {
  const NestingInstance instance = shirts();
  NfpOptions one, three;
  one.threads = 1;
  three.threads = 3;
  auto a = no_fit_polygons(instance, one), b = no_fit_polygons(instance, three);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value().sums, b.value().sums);
  EXPECT_GT(a.value().sums, 100u);
  EXPECT_EQ(write_nfp_lines(a.value(), instance, 1e-6), write_nfp_lines(b.value(), instance, 1e-6));
}

TEST(NfpConcurrency, ALimitInAWorkerStopsThemAll) {
  const NestingInstance instance = shirts();
  Limits limits;
  limits.timeout = std::chrono::nanoseconds(0);  // already over: the first check point throws
  NfpOptions options;
  options.threads = 3;
  options.limits = &limits;
  EXPECT_THROW((void)no_fit_polygons(instance, options), LimitExceeded);
}

TEST(NfpConcurrency, WorkersShareTheCommandsDeadlineAndReportItsLimit) {
  // The command started 10 s ago with a limit of 50 ms: the workers are over at once, and the
  // message names the limit given and the time since the command's start, not what was left.
  const NestingInstance instance = shirts();
  Limits limits;
  limits.timeout = std::chrono::milliseconds(50);
  limits.started = std::chrono::steady_clock::now() - std::chrono::seconds(10);
  NfpOptions options;
  options.threads = 2;
  options.limits = &limits;
  try {
    (void)no_fit_polygons(instance, options);
    ADD_FAILURE() << "no limit reached";
  } catch (const LimitExceeded& e) {
    const std::string message = e.error().message;
    EXPECT_NE(message.find("time limit of 0.05 s reached"), std::string::npos) << message;
    EXPECT_NE(message.find("(10"), std::string::npos) << message;  // "(10 s elapsed)", "(10.0 s ..."
  }
}

TEST(NfpConcurrency, AThrowingProgressCallbackStopsTheWorkers) {
  const NestingInstance instance = shirts();
  NfpOptions options;
  options.threads = 2;
  std::size_t calls = 0;
  options.progress = [&calls](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(done, 0u);  // the first call comes when the workers have started
    EXPECT_GT(total, 100u);
    throw std::runtime_error("stop");
  };
  EXPECT_THROW((void)no_fit_polygons(instance, options), std::runtime_error);
  EXPECT_EQ(calls, 1u);
}

}  // namespace
}  // namespace msum
