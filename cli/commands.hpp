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
Command add_cspace_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_contain_command(CLI::App& app);
Command add_separate_command(CLI::App& app);
Command add_nfp_command(CLI::App& app);
Command add_batch_command(CLI::App& app);
/// The one-line description of `serve`, shared by the server and its launcher.
inline constexpr const char* kServeDescription = "Serve the interactive page and the JSON API over HTTP";

/// msum-serve's `serve`: the HTTP server (serve_command.cpp).
Command add_serve_command(CLI::App& app);
/// msum's `serve`: runs msum-serve from msum's own directory with the same arguments
/// (serve_launcher.cpp).
Command add_serve_launcher(CLI::App& app);

/// The whole command line: parses argv, runs the chosen command, maps every failure to an exit
/// status; `add_serve` registers the serve command (the server itself, or its launcher).
int run_cli(int argc, char** argv, Command (*add_serve)(CLI::App&));

}  // namespace msum::cli
