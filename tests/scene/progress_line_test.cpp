#include "engine/platform/progress_line.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace {

TEST(ProgressLine, WritesNothingWhenTheStreamIsNotATerminal) {
  std::ostringstream out;
  {
    engine::ProgressLine progress("warm-up", 10, out, false);
    for (uint64_t i = 0; i <= 10; ++i) progress.update(i, "cloud 1");
  }
  EXPECT_TRUE(out.str().empty()) << out.str();
}

TEST(ProgressLine, OnATerminalRewritesOneLineAndEndsItWithTheLastState) {
  std::ostringstream out;
  {
    engine::ProgressLine progress("cloudsim", 200, out, true);
    for (uint64_t i = 1; i <= 200; ++i) progress.update(i);
  }
  const std::string text = out.str();
  // The first and the last are always written; the hundreds between, that come
  // faster than ten a second, are not.
  EXPECT_EQ(text.rfind("\rcloudsim: 1/200 (0%)", 0), 0u) << text;
  EXPECT_NE(text.find("\rcloudsim: 200/200 (100%)"), std::string::npos) << text;
  EXPECT_LT(std::count(text.begin(), text.end(), '\r'), 10) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(ProgressLine, AShorterLineBlanksWhatTheLongerOneLeft) {
  std::ostringstream out;
  engine::ProgressLine progress("bench", 2, out, true);
  progress.update(1, "a long detail of the first item");
  progress.update(2);
  const std::string last = out.str().substr(out.str().rfind('\r') + 1);
  EXPECT_EQ(last.rfind("bench: 2/2 (100%)", 0), 0u) << last;
  EXPECT_GE(last.size(), std::string("bench: 1/2 (50%), 0.0 s, a long detail of the first item").size()) << last;
}

TEST(ProgressLine, ClearErasesTheLineAndTheNextUpdateDrawsItAgain) {
  std::ostringstream out;
  {
    engine::ProgressLine progress("bench", 3, out, true);
    progress.update(1);
    progress.clear();
    const std::string cleared = out.str();
    const std::string tail = cleared.substr(cleared.rfind("bench: 1/3"));
    EXPECT_EQ(tail.back(), '\r') << "the line is blanked and the cursor back at its start";
    EXPECT_EQ(tail.find_first_not_of(' ', tail.find('\r') + 1), tail.size() - 1);
    progress.update(2);  // at once, though within a tenth of a second of the last
    EXPECT_NE(out.str().find("bench: 2/3"), std::string::npos);
    progress.clear();
  }
  EXPECT_EQ(out.str().find('\n'), std::string::npos) << "a cleared line leaves no line behind";
}

}  // namespace
