#include "hmadem/io/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>

#include "hmadem/io/run_estimate.hpp"

namespace hmadem::io {
namespace {

std::string orDash(double value, const char* format) {
  return std::isfinite(value) ? fmt::format(fmt::runtime(format), value) : "-";
}

}  // namespace

Progress::Progress(ProgressOptions options) : options_(std::move(options)) {
  terminal_ = options_.terminal.value_or(isatty(fileno(options_.stream)) != 0);
  if (!options_.clock) {
    const auto start = std::chrono::steady_clock::now();
    options_.clock = [start] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
  }
}

Progress::~Progress() {
  if (lineOpen_) fmt::print(options_.stream, "\n");
}

std::string Progress::formatLine(const ProgressState& s, double eta_s) {
  std::string line = s.stage;
  if (s.fraction >= 0) line += fmt::format(" {:3.0f}%", 100.0 * std::min(s.fraction, 1.0));
  line += fmt::format(" | cycle {:g} | height {} mm | air voids {} % | {:.3g} steps/s", s.cycle,
                      orDash(s.height_mm, "{:.2f}"), orDash(s.air_voids_pct, "{:.2f}"),
                      s.steps_per_second);
  line += " | ETA " + clockTime(eta_s);
  return line;
}

double Progress::etaSeconds(const ProgressState& s, double now) const {
  const double done = s.fraction - stageStartFraction_;
  const double elapsed = now - stageStart_s_;
  if (s.fraction < 0 || stageStartFraction_ < 0 || done <= 0 || elapsed <= 0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return elapsed * (1.0 - std::min(s.fraction, 1.0)) / done;
}

void Progress::update(const ProgressState& state) {
  const double now = options_.clock();
  const bool newStage = state.stage != stage_;
  if (newStage) {
    stage_ = state.stage;
    stageStart_s_ = now;
    stageStartFraction_ = state.fraction;
  }
  last_ = state;
  pending_ = true;
  const double interval = terminal_ ? options_.terminalInterval_s : options_.interval_s;
  if (newStage || now - lastShown_s_ >= interval) show(state, now);
}

void Progress::show(const ProgressState& state, double now) {
  const std::string line = formatLine(state, etaSeconds(state, now));
  if (terminal_) {
    // Carriage return and erase-line: the line is redrawn in place.
    fmt::print(options_.stream, "\r\033[K{}", line);
    lineOpen_ = true;
  } else {
    fmt::print(options_.stream, "{}\n", line);
  }
  std::fflush(options_.stream);
  lastShown_s_ = now;
  pending_ = false;
}

void Progress::message(std::string_view text) {
  if (lineOpen_) fmt::print(options_.stream, "\r\033[K");
  fmt::print(options_.stream, "{}\n", text);
  if (lineOpen_) show(last_, options_.clock());
  std::fflush(options_.stream);
}

void Progress::finish() {
  if (pending_) show(last_, options_.clock());
  if (lineOpen_) fmt::print(options_.stream, "\n");
  std::fflush(options_.stream);
  lineOpen_ = false;
}

}  // namespace hmadem::io
