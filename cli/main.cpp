// roughsphere: one executable, subcommands over the libraries (run_roughsphere.hpp).
#include "run_roughsphere.hpp"

int main(int argc, char** argv) { return roughsphere::cli::run_roughsphere(argc, argv); }
