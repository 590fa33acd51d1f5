// SPDX-License-Identifier: Apache-2.0
// msum's `serve`: replaces the process with msum-serve, the same command line linked with the HTTP
// server, found in msum's own directory; every argument after `serve` (--help included) goes to it.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace msum::cli {

namespace {

// The directory of the running executable (from /proc/self/exe), or "" when unknown.
std::string own_directory() {
  std::vector<char> buffer(4096);
  const ssize_t n = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) return "";
  std::string path(buffer.data(), static_cast<std::size_t>(n));
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

int launch(const std::vector<std::string>& arguments) {
  const std::string server = own_directory() + "/msum-serve";
  std::vector<std::string> words{server, "serve"};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  execv(server.c_str(), argv.data());
  const int error = errno;  // execv returns only on failure
  return report(kExitUsage, "msum serve runs the server binary " + server + ", which cannot be started (" +
                                std::strerror(error) + "); it is built and installed beside msum");
}

}  // namespace

Command add_serve_launcher(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("serve", kServeDescription);
  cmd->prefix_command();  // everything after `serve` is the server's
  cmd->set_help_flag();   // msum-serve prints the options
  return {cmd, [cmd] { return launch(cmd->remaining()); }};
}

}  // namespace msum::cli
