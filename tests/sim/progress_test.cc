// Progress on a stream that is not a terminal: plain lines, rate-limited,
// none when quiet.
#include "src/sim/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace auvdive {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[256];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  return s;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(Progress, APipeGetsPlainLinesAtTheInterval) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("long", 100.0, false, f, std::chrono::milliseconds(0));
    bar.update(25.0, "t = 25");
    bar.update(50.0, "t = 50");
    bar.finish("done");
  }
  const std::string s = contents(f);
  std::fclose(f);
  EXPECT_EQ(lines(s), 2) << s;
  EXPECT_NE(s.find("long:  25.0%  t = 25"), std::string::npos) << s;
  EXPECT_NE(s.find("long:  50.0%  t = 50"), std::string::npos) << s;
  EXPECT_EQ(s.find('\r'), std::string::npos) << s;  // no terminal redraws
}

TEST(Progress, AShortRunOnAPipeAndAQuietOnePrintNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar("short", 100.0, false, f, std::chrono::hours(1));
    for (int i = 0; i < 100; ++i) bar.update(i);
    bar.finish("done");
    ProgressBar quiet("quiet", 100.0, true, f, std::chrono::milliseconds(0));
    for (int i = 0; i < 100; ++i) quiet.update(i);
    quiet.finish("done");
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

}  // namespace
}  // namespace auvdive
