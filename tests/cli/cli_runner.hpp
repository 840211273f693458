#pragma once
// Runs the rodyn CLI in-process with stdout and stderr captured (the CLI test suites).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli.hpp"

namespace rodyn {
namespace test {

struct CliResult {
  int rc;
  std::string out, err;
};

/// `rodyn ARGS...` → exit code, captured stdout, captured stderr.
inline CliResult run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "rodyn");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int rc = cli::run(static_cast<int>(argv.size()), argv.data());
  CliResult r{rc, ::testing::internal::GetCapturedStdout(),
              ::testing::internal::GetCapturedStderr()};
  return r;
}

}  // namespace test
}  // namespace rodyn
