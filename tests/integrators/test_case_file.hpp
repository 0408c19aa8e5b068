// A case text written to a file of its own per test (the tools under test read case files):
// ctest runs the tests of one file as parallel processes, so each gets <tmp>/dela_<tool>_<test>.cfg.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace dela::test {

inline std::filesystem::path write_test_case(const std::string& tool, const char* text) {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("dela_" + tool + "_" + test + ".cfg");
  std::ofstream(p) << text;
  return p;
}

}  // namespace dela::test
