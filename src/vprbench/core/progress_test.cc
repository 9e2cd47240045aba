// Progress lines: plain lines at the interval when stderr is not a terminal, one line rewritten in place
// on a terminal, nothing when disabled, and safe to advance from many threads.
#include "vprbench/core/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <thread>
#include <vector>

#include "vprbench/core/error.h"

namespace vprbench {
namespace {

// What a Progress wrote to a temporary FILE.
class Captured {
 public:
  Captured() : file_(std::tmpfile()) {}
  ~Captured() { std::fclose(file_); }
  std::FILE* file() const { return file_; }
  std::string text() const {
    std::fflush(file_);
    std::rewind(file_);
    std::string out;
    for (int c; (c = std::fgetc(file_)) != EOF;) out.push_back(static_cast<char>(c));
    return out;
  }

 private:
  std::FILE* file_;
};

ProgressStyle style(const Captured& out, bool tty, double interval_s) {
  return {.enabled = true, .tty = tty, .min_interval_s = interval_s, .out = out.file()};
}

TEST(Progress, PlainLinesWhenNotATerminal) {
  Captured out;
  {
    Progress progress("hog: encoding", "images", 4, style(out, false, 0));
    progress.advance();
    progress.advance(3);
    progress.finish();
  }
  const std::string text = out.text();
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_NE(text.find("hog: encoding 1/4 images (25%, "), std::string::npos) << text;
  EXPECT_NE(text.find("\nhog: encoding 4/4 images (100%, "), std::string::npos) << text;
  EXPECT_NE(text.find("\nhog: encoding done: 4 images in "), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(Progress, IntervalKeepsQuickStepsToTheirClosingLine) {
  Captured out;
  {
    Progress progress("hog: matching", "queries", 1000, style(out, false, 3600));
    for (int i = 0; i < 1000; ++i) progress.advance();
    progress.finish();
  }
  const std::string text = out.text();
  EXPECT_EQ(text.rfind("hog: matching done: 1000 queries in ", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
}

TEST(Progress, TerminalRewritesOneLine) {
  Captured out;
  {
    Progress progress("cohog: matching", "queries", 2, style(out, true, 0));
    progress.advance();
    progress.advance();
    progress.finish();
  }
  const std::string text = out.text();
  EXPECT_EQ(text.rfind("\rcohog: matching 1/2 queries (50%, ", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;  // only the closing line ends one
  EXPECT_EQ(text.back(), '\n');
}

TEST(Progress, UnfinishedTerminalLineIsEndedSoAnErrorStartsClean) {
  Captured out;
  { Progress("hog: encoding", "images", 2, style(out, true, 0)).advance(); }
  EXPECT_EQ(out.text().back(), '\n') << out.text();
}

TEST(Progress, DisabledPrintsNothing) {
  Captured out;
  ProgressStyle off = style(out, false, 0);
  off.enabled = false;
  {
    Progress progress("hog: encoding", "images", 2, off);
    progress.advance(2);
    progress.finish();
  }
  EXPECT_EQ(out.text(), "");
}

TEST(Progress, ManyThreadsCountEveryItemAndPrintWholeLines) {
  Captured out;
  Progress progress("x: matching", "queries", 4000, style(out, false, 0));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) progress.advance();
    });
  for (auto& thread : threads) thread.join();
  progress.finish();
  EXPECT_EQ(progress.done(), 4000u);
  const std::string text = out.text();
  std::size_t start = 0, lines = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1, ++lines)
    EXPECT_EQ(text.compare(start, 12, "x: matching "), 0) << text.substr(start, end - start);
  EXPECT_GE(lines, 2u);
}

TEST(Progress, IntervalFromTheEnvironment) {
  ::setenv("VPRBENCH_PROGRESS_INTERVAL_S", "0.5", 1);
  EXPECT_EQ(ProgressStyle::for_stderr(true).min_interval_s, 0.5);
  ::setenv("VPRBENCH_PROGRESS_INTERVAL_S", "soon", 1);
  EXPECT_THROW(ProgressStyle::for_stderr(true), Error);
  ::unsetenv("VPRBENCH_PROGRESS_INTERVAL_S");
  EXPECT_GT(ProgressStyle::for_stderr(true).min_interval_s, 0.0);
}

}  // namespace
}  // namespace vprbench
