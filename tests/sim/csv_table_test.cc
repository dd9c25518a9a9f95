#include "src/sim/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace auvdive {
namespace {

TEST(CsvTable, ReadsNumbersAndMarksTextAsNaN) {
  const auto p = std::filesystem::temp_directory_path() / "auvdive-csv-test.csv";
  std::ofstream(p) << "t,depth,qp_status\n0,1.5,optimal\n0.1,-2e-3,soft\n";
  const CsvTable t = read_csv(p.string());
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.names, (std::vector<std::string>{"t", "depth", "qp_status"}));
  EXPECT_DOUBLE_EQ(t.at("depth")[1], -2e-3);
  EXPECT_TRUE(std::isnan(t.at("qp_status")[0]));
  EXPECT_THROW(t.at("pitch"), std::runtime_error);
  std::filesystem::remove(p);
}

TEST(CsvTable, RaggedRowNamesTheLine) {
  const auto p = std::filesystem::temp_directory_path() / "auvdive-csv-ragged.csv";
  std::ofstream(p) << "a,b\n1,2\n3\n";
  try {
    read_csv(p.string());
    FAIL() << "no error for a ragged row";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_csv("/nonexistent/file.csv"), std::runtime_error);
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace auvdive
