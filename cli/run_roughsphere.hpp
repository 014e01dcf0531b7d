#pragma once
// The whole `roughsphere` command line: parses argv, runs the chosen subcommand, and maps errors
// to the exit codes of exit_codes.hpp. main.cpp only calls it (so CLI11 is compiled with the
// other command files, in the library's unity batches).
namespace roughsphere::cli {

int run_roughsphere(int argc, char** argv);

}  // namespace roughsphere::cli
