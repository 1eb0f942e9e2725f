#pragma once
// Pieces of summary.json and of failure reporting that every protocol shares.

#include <nlohmann/json.hpp>

#include "hmadem/core/error.hpp"
#include "hmadem/protocol/run_output.hpp"
#include "hmadem/protocol/scenario_setup.hpp"
#include "hmadem/protocol/specimen_state.hpp"

namespace hmadem::protocol {

// The `specimen` object that `hmadem voids RUN_DIR` reads: mold shape and size, bottom, height,
// and the eq. 4-1 ratios.
nlohmann::json specimenJson(const MoldDefinition& mold, double height_mm, VoidsRatios ratios);

// A run that went unstable: says so in log.txt and on stderr, marks `summaryExtra` with
// status "unstable" and the message, and returns exit code 1 (files written so far are kept).
int reportInstability(const InstabilityError& error, RunOutput& output,
                      nlohmann::json& summaryExtra);

}  // namespace hmadem::protocol
