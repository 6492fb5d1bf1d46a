// File helpers for tests, and a test fixture that gives each test a fresh folder of its own under the system's temp folder,
// removed after the test. Derive from it and name the folder:
//   class RosMap : public hyposcope::testing::TempDirTest {
//    protected:
//     RosMap() : TempDirTest("ros") {}
//   };
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

namespace hyposcope::testing {

// A whole file's bytes ("" when it cannot be read), and the other way round.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline void spit(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

class TempDirTest : public ::testing::Test {
 protected:
  explicit TempDirTest(std::string tag) : tag_(std::move(tag)) {}

  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("hyposcope_" + tag_ + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes `bytes` to dir_/name and returns the path.
  std::filesystem::path write(const std::string& name, const std::string& bytes) {
    spit(dir_ / name, bytes);
    return dir_ / name;
  }

  std::filesystem::path dir_;

 private:
  std::string tag_;
};

}  // namespace hyposcope::testing
