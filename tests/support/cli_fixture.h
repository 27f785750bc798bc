// tests/support/cli_fixture.h — a scratch folder per test and the command-line program run in
// it, for the tests that drive `dlmflutter` as a user does (exit status, stdout, stderr, files).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace dlmf::testing {

inline std::string ReadAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The bundled Goland wing deck (examples/goland_wing).
inline const char* kGolandDeck = DLMF_SOURCE_DIR "/examples/goland_wing/goland.bdf";

class CliFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("dlmf_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Runs the CLI with `args` (after an optional environment prefix); stdout/stderr kept.
  int Run(const std::string& args, const std::string& env = "") {
    const std::string cmd = env + " " + std::string(DLMF_CLI_PATH) + " " + args + " > " +
                            (dir_ / "stdout.txt").string() + " 2> " + (dir_ / "stderr.txt").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string Err() const { return ReadAll(dir_ / "stderr.txt"); }
  std::string Out() const { return ReadAll(dir_ / "stdout.txt"); }

  /// `text` with each (from, to) replaced once (each must be found) and `extra` inserted
  /// before ENDDATA, written as `name` in the scratch folder.
  std::string WriteVariant(const std::string& name, std::string text,
                           const std::vector<std::pair<std::string, std::string>>& replace,
                           const std::string& extra = "") {
    for (const auto& [from, to] : replace) {
      const auto p = text.find(from);
      EXPECT_NE(p, std::string::npos) << from;
      if (p != std::string::npos) text.replace(p, from.size(), to);
    }
    if (!extra.empty()) {
      const auto e = text.rfind("ENDDATA");
      text.insert(e == std::string::npos ? text.size() : e, extra);
    }
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  std::filesystem::path dir_;
};

}  // namespace dlmf::testing
