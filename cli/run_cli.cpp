// SPDX-License-Identifier: Apache-2.0
// The msum command line shared by msum and msum-serve: parses arguments, runs one subcommand, maps every failure to an exit status.
#include <CLI/CLI.hpp>
#include <iostream>
#include <iterator>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "msum/error.hpp"
#include "version.hpp"

namespace msum::cli {
namespace {

/// "msum: unknown command 'frobnicate'" rather than CLI11's "The following argument was not
/// expected", when the first argument is not an option and names no command.
bool unknown_command(int argc, char** argv, const Command* first, const Command* last) {
  if (argc < 2 || argv[1][0] == '-') return false;
  std::string name = argv[1];
  std::string names;
  for (const Command* c = first; c != last; ++c) {
    if (c->app->check_name(name)) return false;
    names += (names.empty() ? "" : ", ") + c->app->get_name();
  }
  report(kExitUsage, "unknown command '" + name + "' (the commands are " + names + "; run `msum --help`)");
  return true;
}

int run(int argc, char** argv, Command (*add_serve)(CLI::App&)) {
  CLI::App app{"msum: exact Minkowski sums of polygons with holes", "msum"};
  app.set_version_flag("--version", std::string("msum ") + MSUM_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Run `msum COMMAND --help` for the options of a command.\n"
      "Exit status: 0 ok, 2 usage error, 3 invalid input, 4 input outside the exact range,\n"
      "5 a limit reached (--timeout, --max-memory), 66 an input file cannot be opened or read,\n"
      "70 internal error (a bug).");
  const Command commands[] = {add_sum_command(app), add_decompose_command(app), add_bench_command(app),
                              add_boolean_command(app), add_cspace_command(app), add_plan_command(app),
                              add_contain_command(app), add_separate_command(app), add_nfp_command(app),
                              add_batch_command(app), add_serve(app)};
  if (unknown_command(argc, argv, std::begin(commands), std::end(commands))) return kExitUsage;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help and --version print and exit 0
    // CLI11's own messages ("The following argument was not expected: x") get the msum: prefix of
    // every other error, and say which --help to read.
    std::string help = "msum --help";
    for (const Command& c : commands)
      if (c.app->parsed()) help = "msum " + c.app->get_name() + " --help";
    return report(kExitUsage, std::string(e.what()) + "\nRun `" + help + "` for the options.");
  }
  for (const Command& c : commands)
    if (c.app->parsed()) return c.run();
  return kExitUsage;
}

}  // namespace

int run_cli(int argc, char** argv, Command (*add_serve)(CLI::App&)) {
  try {
    return run(argc, argv, add_serve);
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

}  // namespace msum::cli

