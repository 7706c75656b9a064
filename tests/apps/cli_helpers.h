#pragma once
// Running the sitesim executable from tests: exit code, stdout and stderr.
#include <sys/wait.h>

#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sitesim::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

inline std::string sitesim_binary() { return std::string(SITESIM_BINARY_DIR) + "/bin/sitesim"; }
inline std::string source_path(const std::string& rel) {
  return std::string(SITESIM_SOURCE_DIR) + "/" + rel;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh empty directory under the build tree for one test. The current
/// test's full name is part of the path, so tests that ctest runs in parallel
/// processes (each parameter of a TEST_P too) never share a directory.
inline std::filesystem::path scratch_dir(const std::string& name) {
  std::string test = "outside-test";
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    test = std::string(info->test_suite_name()) + "." + info->name();
    for (char& c : test)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
  }
  const auto dir = std::filesystem::path(SITESIM_BINARY_DIR) / "test-scratch" / test / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `sitesim ARGS` (ARGS already shell-quoted) with stdout/stderr captured.
inline CommandResult run_sitesim(const std::string& args, const std::string& scratch) {
  const std::string out = scratch + "/stdout.txt", err = scratch + "/stderr.txt";
  const std::string cmd = sitesim_binary() + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace sitesim::test
