#include "hmadem/protocol/run_report.hpp"

#include <fmt/core.h>

namespace hmadem::protocol {

nlohmann::json specimenJson(const MoldDefinition& mold, double height_mm, VoidsRatios ratios) {
  nlohmann::json j;
  j["shape"] = mold.shape == MoldShape::Cylinder ? "cylinder" : "box";
  if (mold.shape == MoldShape::Cylinder) {
    j["diameter_mm"] = mold.diameter_mm;
  } else {
    j["length_mm"] = mold.length_mm;
    j["width_mm"] = mold.width_mm;
  }
  j["bottom_mm"] = 0.0;
  j["height_mm"] = height_mm;
  j["fine_to_coarse"] = ratios.fineToCoarse;
  j["binder_to_coarse"] = ratios.binderToCoarse;
  return j;
}

int reportInstability(const InstabilityError& error, RunOutput& output,
                      nlohmann::json& summaryExtra) {
  output.log().print("error: run unstable: {}", error.what());
  fmt::print(stderr, "hmadem: run unstable: {}\n", error.what());
  summaryExtra["status"] = "unstable";
  summaryExtra["error"] = error.what();
  return 1;
}

}  // namespace hmadem::protocol
