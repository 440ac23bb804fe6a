// Runs the rlpr-lab binary (RLPR_CLI, set by the test target) and captures what it printed.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "rlpr_paths.h"

namespace clitest {

/// Exit code and output of one run.
struct CmdResult {
  int code = 0;
  std::string out;  ///< stdout and stderr together
};

/// Runs `rlpr-lab ARGS` through the shell, with `env` ("NAME=VALUE ...") before it and in
/// folder `cwd` when given; code -1 if it could not start or did not exit.
inline CmdResult run(const std::string& args, const std::string& env = "",
                     const std::string& cwd = "") {
  std::string cmd = (cwd.empty() ? "" : "cd '" + cwd + "' && ") + (env.empty() ? "" : env + " ") +
                    std::string(RLPR_CLI) + " " + args + " 2>&1";
  CmdResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// The whole content of file `p` (empty if it cannot be read).
inline std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// An empty folder for the running test: RLPR_BINARY_DIR/`group`/TEST_NAME, emptied first.
inline std::filesystem::path freshTestDir(const std::filesystem::path& group) {
  const std::filesystem::path dir = std::filesystem::path(RLPR_BINARY_DIR) / group /
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace clitest
