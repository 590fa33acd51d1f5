// SPDX-License-Identifier: Apache-2.0
// The msum command-line tool: parses arguments, runs one subcommand, maps every failure to an exit status.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "version.hpp"

namespace msum::cli {
namespace {

int run(int argc, char** argv) {
  CLI::App app{"msum: exact Minkowski sums of polygons with holes", "msum"};
  app.set_version_flag("--version", std::string("msum ") + MSUM_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Run `msum COMMAND --help` for the options of a command.\n"
      "Exit status: 0 ok, 2 usage error, 3 invalid input, 4 input outside the exact range,\n"
      "66 an input file cannot be opened or read, 70 internal error (a bug).");
  const Command commands[] = {add_sum_command(app), add_decompose_command(app), add_bench_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;  // --help and --version exit 0
  }
  for (const Command& c : commands)
    if (c.app->parsed()) return c.run();
  return kExitUsage;
}

}  // namespace
}  // namespace msum::cli

int main(int argc, char** argv) {
  using namespace msum::cli;
  try {
    return run(argc, argv);
  } catch (const msum::InputError& e) {
    return report(e.error());
  } catch (const msum::InternalError& e) {
    return report(kExitInternal, std::string("internal error (a bug in msum): ") + e.what());
  } catch (const std::exception& e) {
    return report(kExitInternal, std::string("internal error (a bug in msum): ") + e.what());
  } catch (...) {
    return report(kExitInternal, "internal error (a bug in msum): unknown exception");
  }
}
