#include "cli/cli.hpp"

int main(int argc, char** argv) { return rodyn::cli::run(argc, argv); }
