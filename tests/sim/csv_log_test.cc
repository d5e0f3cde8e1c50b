// The log written and read back: the reader gives the writer's values to its 9 digits,
// and names the file and the line of a malformed row.
#include "sim/csv_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/test_dir.h"

namespace mmc::sim {
namespace {

TEST(CsvLogTest, ReadBackGivesTheRowsWrittenToNineDigits) {
  const mmc::testing::TestDir dir;
  const std::string path = dir / "log.csv";
  {
    CsvLog log(path, {"t", "pitch", "f"});
    for (int i = 0; i < 50; ++i) log.Write({0.01 * i, std::sin(0.3 * i) * 1e-3, -120.0 + 7.3 * i});
    log.Close();
  }
  const CsvTable t = ReadCsv(path);
  ASSERT_EQ(t.columns, (std::vector<std::string>{"t", "pitch", "f"}));
  ASSERT_EQ(t.values.size(), 150u);
  for (int i = 0; i < 50; ++i) {
    EXPECT_NEAR(t.values[3 * i + 0], 0.01 * i, 1e-11);
    EXPECT_NEAR(t.values[3 * i + 1], std::sin(0.3 * i) * 1e-3, 1e-12);
    EXPECT_NEAR(t.values[3 * i + 2], -120.0 + 7.3 * i, 1e-6);
  }
}

TEST(CsvLogTest, AMalformedRowNamesTheFileAndTheLine) {
  const mmc::testing::TestDir dir;
  const std::string path = dir / "bad.csv";
  for (const char* body : {"1,2\n3\n", "1,2\n3,x\n", "1,2\n3,4,5\n"}) {
    std::ofstream(path) << "a,b\n" << body;
    try {
      ReadCsv(path);
      ADD_FAILURE() << "no error for " << body;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), path + ": line 3: expected 2 numbers separated by commas");
    }
  }
  EXPECT_THROW(ReadCsv(dir / "no_such.csv"), std::runtime_error);
}

}  // namespace
}  // namespace mmc::sim
