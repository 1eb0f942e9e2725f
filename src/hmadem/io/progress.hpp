#pragma once
// Progress of a long run: on a terminal one line updated in place; otherwise (CI, a pipe, a
// batch queue) a plain line at most every `interval_s` seconds so logs stay short.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace hmadem::io {

struct ProgressState {
  std::string stage;  // "settle", "compact", ...
  // Fraction of the work done in [0, 1], for the ETA; negative when unknown.
  double fraction = -1.0;
  double cycle = 0.0;  // gyrations, cycles or passes
  double height_mm = std::numeric_limits<double>::quiet_NaN();
  double air_voids_pct = std::numeric_limits<double>::quiet_NaN();
  std::int64_t steps = 0;
  double steps_per_second = 0.0;
};

struct ProgressOptions {
  double interval_s = 10.0;         // between plain lines when not on a terminal
  double terminalInterval_s = 0.2;  // between redraws on a terminal (5 per second)
  std::FILE* stream = stderr;
  std::optional<bool> terminal;   // default: isatty(stream)
  std::function<double()> clock;  // seconds; default: steady clock (tests inject one)
};

class Progress {
 public:
  explicit Progress(ProgressOptions options = {});
  // Ends an open in-place line, so an error message after an exception starts on its own line.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(const ProgressState& state);
  // A line that scrolls above the progress line (for RunLog::setEchoSink).
  void message(std::string_view text);
  // Prints the last state if it was not shown, and ends the in-place line.
  void finish();

  // "settle  42% | cycle 0 | height 112.30 mm | air voids 7.10 % | 1.2e+06 steps/s | ETA 1:23".
  static std::string formatLine(const ProgressState& state, double eta_s);
  // Seconds left from the rate of progress since the stage began; NaN when unknown.
  double etaSeconds(const ProgressState& state, double now) const;

 private:
  void show(const ProgressState& state, double now);

  ProgressOptions options_;
  bool terminal_;
  std::string stage_;
  double stageStart_s_ = 0.0;
  double stageStartFraction_ = -1.0;
  double lastShown_s_ = -std::numeric_limits<double>::infinity();
  bool pending_ = false;   // the latest state has not been shown
  bool lineOpen_ = false;  // an in-place line is on the terminal
  ProgressState last_;
};

}  // namespace hmadem::io
