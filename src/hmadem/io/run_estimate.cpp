#include "hmadem/io/run_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hmadem::io {

double RunPlan::steps() const {
  double total = 0.0;
  for (const StagePlan& s : stages) total += s.steps;
  return total;
}

std::string clockTime(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const auto s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
  return fmt::format("{}:{:02d}", s / 60, s % 60);
}

std::string describePlan(const RunPlan& plan) {
  std::string line = fmt::format("plan: {} particles", plan.particles);
  for (const StagePlan& s : plan.stages) {
    line += fmt::format("; {} {}{:.3g} steps", s.stage, s.atMost ? "at most " : "", s.steps);
    if (!s.why.empty()) line += " (" + s.why + ")";
  }
  return line;
}

std::string describeEstimate(const RunPlan& plan, double stepsPerSecond, double measured_s,
                             const std::string& stage) {
  std::string line = fmt::format("estimate: {:.3g} steps/s measured over the first {:.1f} s of {}:",
                                 stepsPerSecond, measured_s, stage);
  bool anyAtMost = false;
  for (std::size_t i = 0; i < plan.stages.size(); ++i) {
    const StagePlan& s = plan.stages[i];
    anyAtMost = anyAtMost || s.atMost;
    line += fmt::format("{} {} {}{}", i == 0 ? "" : ",", s.stage, s.atMost ? "at most " : "",
                        clockTime(s.steps / stepsPerSecond));
  }
  line += fmt::format("; {} in all at this rate{}", clockTime(plan.steps() / stepsPerSecond),
                      anyAtMost ? " or less" : "");
  if (stage == "settle" && plan.stages.size() > 1) {
    // Falling particles have few contacts: the first seconds step faster than the rest.
    line +=
        " (measured while the particles fall: the rest runs slower; the compaction is "
        "estimated again once measured)";
  }
  return line;
}

double projectedTotal_s(const RunPlan& plan, double doneSteps, double stepsPerSecond,
                        double elapsed_s) {
  return elapsed_s + std::max(0.0, plan.steps() - doneSteps) / stepsPerSecond;
}

std::string describeRevision(double stepsPerSecond, double total_s, double elapsed_s,
                             double previousTotal_s) {
  return fmt::format(
      "estimate revised: {:.3g} steps/s now: {} in all ({} left), not {} as estimated",
      stepsPerSecond, clockTime(total_s), clockTime(total_s - elapsed_s),
      clockTime(previousTotal_s));
}

}  // namespace hmadem::io
