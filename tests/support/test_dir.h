// A folder of the running test's own, for every file a test writes.
//
// ctest runs each test case as its own process, several at once, and two test runs may
// share a machine (two build folders, the sanitized suite beside the release one). A
// fixed name under the temporary folder is then written by one case while another reads
// it. This folder's name holds the test case and the process:
//   <testing::TempDir()>/<Suite>.<Case>.<pid>[.<n>]     ('/' of a parameterised name -> '_')
// It is made empty when constructed and removed when destroyed, except after a failure,
// when it is kept (and named on stderr) so that its files can be read.
//
// This header is the only place under tests/ that may name the temporary folder: the
// lint tests/build/temp_paths_lint.py fails on any other.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>

namespace mmc::testing {

class TestDir {
 public:
  TestDir() : path_(UniquePath()) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TestDir() {
    if (::testing::Test::HasFailure()) {
      std::cerr << "the failed test's files are kept in " << path_ << "\n";
      return;
    }
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TestDir(const TestDir&) = delete;
  TestDir& operator=(const TestDir&) = delete;

  const std::string& path() const { return path_; }
  // path()/name
  std::string operator/(std::string_view name) const { return path_ + "/" + std::string(name); }

 private:
  static std::string UniquePath() {
    static std::atomic<int> made{0};
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "no_test";
    std::replace(name.begin(), name.end(), '/', '_');
    name += "." + std::to_string(getpid());
    if (const int n = made++; n > 0) name += "." + std::to_string(n);
    return (std::filesystem::path(::testing::TempDir()) / name).lexically_normal().string();
  }

  std::string path_;
};

}  // namespace mmc::testing
