#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "learners/progress.hpp"

namespace mrta {

namespace {
// What `use` printed through a Progress writing to a temporary file.
template <typename Use>
std::string printed(int total, bool quiet, Use use) {
  std::FILE* file = std::tmpfile();
  {
    Progress progress("train", total, file, quiet);
    use(progress);
  }
  std::rewind(file);
  std::string text;
  for (int c; (c = std::fgetc(file)) != EOF;) text.push_back(static_cast<char>(c));
  std::fclose(file);
  return text;
}

std::string run_progress(int total, int first, bool quiet) {
  return printed(total, quiet, [&](Progress& progress) {
    for (int done = first + 1; done <= total; ++done) progress.update(done, "cost 1.0");
    progress.finish("ok");
  });
}
}  // namespace

TEST(Progress, LogsGetAPlainLinePerTenPercentWithEta) {
  const std::string text = run_progress(100, 0, false);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 11);  // 10 %, 20 %, ..., 100 %, then done
  EXPECT_NE(text.find("train 50/100 (50%)"), std::string::npos) << text;
  EXPECT_NE(text.find("ETA"), std::string::npos);
  EXPECT_EQ(text.find('\r'), std::string::npos);  // no terminal redraws in a file
}

TEST(Progress, ResumedRunCountsFromWhereItStartedAndQuietPrintsNothing) {
  const std::string text = run_progress(100, 60, false);
  EXPECT_EQ(text.find("train 10/100"), std::string::npos);
  EXPECT_NE(text.find("train 100/100 (100%)"), std::string::npos) << text;
  EXPECT_TRUE(run_progress(100, 0, true).empty());
}

TEST(Progress, WarningsAreLinesOfTheirOwnEvenWhenQuiet) {
  for (const bool quiet : {false, true}) {
    const std::string text = printed(10, quiet, [](Progress& progress) {
      progress.update(1, "cost 1.0");
      progress.warn("the policy was uniform");
      progress.update(2, "cost 1.0");
    });
    EXPECT_NE(text.find("mrta: warning: the policy was uniform\n"), std::string::npos) << text;
    EXPECT_EQ(text.find("train 1/10") != std::string::npos, !quiet) << text;
  }
}

TEST(FormatDuration, ReadsLikeAClock) {
  EXPECT_EQ(format_duration(12.4), "12s");
  EXPECT_EQ(format_duration(187), "3m07s");
  EXPECT_EQ(format_duration(3720), "1h02m");
  EXPECT_EQ(format_duration(-5), "0s");
}

}  // namespace mrta
