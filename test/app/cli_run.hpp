#pragma once
// What the CLI tests share: running a shell command (the regrip executable,
// REGRIP_BINARY) for its exit status and stdout, and a scratch directory per test.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace regrip::test {

struct CliRun {
  int status;       ///< exit status; 128 + the signal when killed
  std::string out;  ///< stdout (add 2>&1 to the command for stderr too)
};

/// Runs `command` with /bin/sh.
inline CliRun runCommand(const std::string& command) {
  FILE* p = popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st), out};
}

/// <tmp>/regrip_<prefix>_<current test's name>_<pid>, made empty: each test its own
/// (ctest runs tests in parallel, and other checkouts may run the same tests at the
/// same time). The caller removes it.
inline std::filesystem::path scratchDir(const std::string& prefix) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("regrip_" + prefix + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                    std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace regrip::test
