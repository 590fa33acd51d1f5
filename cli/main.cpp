// SPDX-License-Identifier: Apache-2.0
// The msum command-line tool. `msum serve` runs the server binary msum-serve beside it, so that
// msum itself does not load the HTTP library and the TLS and compression libraries it pulls in.
#include "commands.hpp"

int main(int argc, char** argv) { return msum::cli::run_cli(argc, argv, msum::cli::add_serve_launcher); }
