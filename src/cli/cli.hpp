#pragma once
// The `rodyn` command-line tool (apps/rodyn/main.cpp only calls run()).

namespace rodyn {
namespace cli {

/// Runs the command line; returns the process exit code (0 success, 1 error, 2 usage).
int run(int argc, char** argv);

}  // namespace cli
}  // namespace rodyn
