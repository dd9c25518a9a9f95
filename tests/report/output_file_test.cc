// Checked output files and figures that fail like any other file.
#include "src/report/output_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/report/plot.h"

namespace auvdive {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("auvdive-output-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string close_error(OutputFile& f) {
  try {
    f.close();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputFile, WritesEveryByteAcrossTheBuffer) {
  const fs::path d = fresh_dir("bytes");
  std::string expected;
  OutputFile f((d / "a.txt").string());
  for (int i = 0; i < 20000; ++i) {
    const std::string line = std::to_string(i) + ",row\n";
    f.write(line);
    expected += line;
  }
  f.write(std::string(200000, 'x'));  // larger than the buffer
  expected += std::string(200000, 'x');
  f.close();
  EXPECT_EQ(slurp(d / "a.txt"), expected);
  fs::remove_all(d);
}

TEST(OutputFile, AFullDiskIsNamedAtClose) {
  OutputFile f("/dev/full");
  ASSERT_TRUE(f.ok());  // opening works, writing does not
  f.write("some rows\n");
  EXPECT_TRUE(f.ok());  // still buffered
  f.flush();
  EXPECT_FALSE(f.ok());
  f.write("more rows, skipped\n");
  EXPECT_EQ(close_error(f), "/dev/full: cannot write: No space left on device");
}

TEST(OutputFile, AFileThatCannotBeOpenedIsNamed) {
  const fs::path d = fresh_dir("open");
  fs::create_directory(d / "taken");
  OutputFile f((d / "taken").string());
  EXPECT_FALSE(f.ok());
  f.write("nothing");
  EXPECT_THAT(close_error(f),
              HasSubstr((d / "taken").string() + ": cannot open for writing: Is a directory"));
  EXPECT_THROW(write_output_file((d / "missing" / "x").string(), "x"), OutputError);
  fs::remove_all(d);
}

TEST(OutputFile, ReplaceLeavesTheOldFileUntilTheNewOneIsWhole) {
  const fs::path d = fresh_dir("replace");
  const std::string path = (d / "runs.jsonl").string();
  replace_output_file(path, "old\n");
  fs::create_symlink("/dev/full", d / "runs.jsonl.tmp");  // the new one cannot be written
  EXPECT_THROW(replace_output_file(path, "new\n"), OutputError);
  EXPECT_EQ(slurp(path), "old\n");
  fs::remove(d / "runs.jsonl.tmp");
  replace_output_file(path, "new\n");
  EXPECT_EQ(slurp(path), "new\n");
  EXPECT_FALSE(fs::exists(d / "runs.jsonl.tmp"));
  fs::remove_all(d);
}

TEST(OutputFile, ADirectoryBehindAFileNamesTheFile) {
  const fs::path d = fresh_dir("mkdir");
  std::ofstream(d / "plain") << "x";
  try {
    create_output_directory((d / "plain" / "figures").string());
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr((d / "plain").string() + ": cannot create the directory"));
  }
  create_output_directory((d / "a" / "b").string());
  EXPECT_TRUE(fs::is_directory(d / "a" / "b"));
  fs::remove_all(d);
}

TEST(OutputFile, FailuresAreCollectedAndReportedTogether) {
  OutputFailures failures;
  failures.attempt([] { write_output_file("/dev/full", "x"); });
  failures.attempt([] {});
  failures.attempt([] { throw OutputError("b.csv: cannot write: reason"); });
  ASSERT_EQ(failures.messages().size(), 2u);
  try {
    failures.throw_if_any();
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/full: cannot write"));
    EXPECT_THAT(e.what(), HasSubstr("; b.csv: cannot write: reason"));
  }
}

report::Figure small_figure() {
  report::Figure fig;
  fig.title = "test";
  fig.panels.push_back({"p", "y", {{"s", {0, 1, 2}, {0, 1, 4}}}, {}, false});
  return fig;
}

// PLplot ends the process when it cannot open its file: if it did, this
// test binary would stop here.
TEST(Figure, AFigureThatCannotBeWrittenFailsWithoutEndingTheProcess) {
  const fs::path d = fresh_dir("figure");
  std::ofstream(d / "figures") << "a file, not a directory";
  std::string error;
  EXPECT_FALSE(report::write_png(small_figure(), (d / "figures" / "a.png").string(), &error));
  EXPECT_THAT(error, HasSubstr((d / "figures").string()));

  fs::create_directory(d / "b.png");
  error.clear();
  EXPECT_FALSE(report::write_png(small_figure(), (d / "b.png").string(), &error));
  EXPECT_THAT(error, HasSubstr((d / "b.png").string() + ": cannot open for writing"));

  fs::create_symlink("/dev/full", d / "c.png");
  error.clear();
  EXPECT_FALSE(report::write_png(small_figure(), (d / "c.png").string(), &error));
  EXPECT_THAT(error, HasSubstr("No space left on device"));

  // and a figure that can be written is a whole PNG
  ASSERT_TRUE(report::write_png(small_figure(), (d / "d.png").string(), &error)) << error;
  const std::string png = slurp(d / "d.png");
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
  fs::remove_all(d);
}

}  // namespace
}  // namespace auvdive
