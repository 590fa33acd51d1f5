// SPDX-License-Identifier: Apache-2.0
// msum-serve: the msum command line with the HTTP server (`msum serve` runs this binary).
#include "commands.hpp"

int main(int argc, char** argv) { return msum::cli::run_cli(argc, argv, msum::cli::add_serve_command); }
