// SPDX-License-Identifier: Apache-2.0
// The subcommands of msum: each registers its options and returns how to run it.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace msum::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  ///< returns the exit status
};

Command add_sum_command(CLI::App& app);
Command add_decompose_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_boolean_command(CLI::App& app);
Command add_serve_command(CLI::App& app);

}  // namespace msum::cli
