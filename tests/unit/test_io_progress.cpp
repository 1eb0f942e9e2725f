// Progress display and run log. With an injected clock: off a terminal a plain line at most
// every interval (10 s by default) plus one per stage change, so a CI log of a long run stays
// short; the ETA follows from the rate of progress (exact here: progress is linear in time).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "hmadem/io/progress.hpp"
#include "hmadem/io/run_log.hpp"

namespace hmadem::io {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  for (int c; (c = std::fgetc(f)) != EOF;) out.push_back(static_cast<char>(c));
  return out;
}

int countLines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(Progress, PlainLinesAtMostEveryIntervalOffATerminal) {
  std::FILE* out = std::tmpfile();
  double now = 0.0;
  {
    Progress progress({10.0, 0.2, out, false, [&] { return now; }});
    ProgressState s{"settle", 0.0, 0.0, 170.0, 30.0, 0, 1e6};
    // 100 s of updates every 0.5 s: lines at 0, 10, 20, ..., 90 s, i.e. 10 lines.
    for (int i = 0; i < 200; ++i) {
      now = 0.5 * i;
      s.fraction = now / 200.0;
      progress.update(s);
    }
    // A new stage shows at once, whatever the interval.
    now = 100.1;
    progress.update({"compact", 0.0, 1.0, 150.0, 12.0, 0, 1e6});
    progress.finish();  // the last state was shown already: nothing more
  }
  const std::string text = contents(out);
  EXPECT_EQ(countLines(text), 11) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("compact"), std::string::npos);
  std::fclose(out);
}

TEST(Progress, EtaFromTheRateOfTheCurrentStage) {
  std::FILE* out = std::tmpfile();
  double now = 0.0;
  Progress progress({10.0, 0.2, out, false, [&] { return now; }});
  progress.update({"compact", 0.2, 0.0, 150.0, 12.0, 0, 1e6});
  now = 30.0;
  const ProgressState later{"compact", 0.5, 40.0, 130.0, 6.0, 0, 1e6};
  progress.update(later);
  // 0.3 of the work in 30 s leaves 0.5 for 50 s (exact: linear progress).
  EXPECT_DOUBLE_EQ(progress.etaSeconds(later, now), 50.0);
  EXPECT_EQ(
      Progress::formatLine(later, 50.0),
      "compact  50% | cycle 40 | height 130.00 mm | air voids 6.00 % | 1e+06 steps/s | ETA 0:50");
  EXPECT_NE(Progress::formatLine({"settle", -1.0}, NAN).find("height - mm | air voids - %"),
            std::string::npos);
  EXPECT_NE(Progress::formatLine(later, 3725.0).find("ETA 1:02:05"), std::string::npos);
  std::fclose(out);
}

TEST(Progress, TerminalLineIsRedrawnInPlace) {
  std::FILE* out = std::tmpfile();
  double now = 0.0;
  {
    Progress progress({10.0, 0.25, out, true, [&] { return now; }});
    for (int i = 0; i < 10; ++i) {
      now = 0.125 * i;  // redraws at most every 0.25 s: at 0, 0.25, ..., 1 s
      progress.update({"settle", 0.1 * i, 0.0, 170.0, 30.0, i, 1e6});
    }
    progress.message("stage settle done");
    progress.finish();
  }
  const std::string text = contents(out);
  // 5 draws, then the message clears the line and redraws it (so finish() has nothing left).
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 5 + 2);
  EXPECT_NE(text.find("stage settle done\n"), std::string::npos);
  EXPECT_EQ(text.back(), '\n');
  std::fclose(out);
}

TEST(RunLog, TimestampedLinesOnDisk) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("hmadem_test_io_log_" + std::to_string(getpid()) + ".txt");
  std::vector<std::string> echoed;
  {
    RunLog log(path.string(), true);
    log.setEchoSink([&](std::string_view m) { echoed.emplace_back(m); });
    log.line("scenario examples/settle.toml");
    log.print("settled after {} steps", 12000);
    std::ifstream in(path);  // on disk before the log closes
    std::string first;
    std::getline(in, first);
    const std::regex stamp(R"(\d{4}-\d\d-\d\d \d\d:\d\d:\d\d  \+\d+\.\d{3} s  scenario .*)");
    EXPECT_TRUE(std::regex_match(first, stamp)) << first;
  }
  EXPECT_EQ(echoed, (std::vector<std::string>{"scenario examples/settle.toml",
                                              "settled after 12000 steps"}));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hmadem::io
