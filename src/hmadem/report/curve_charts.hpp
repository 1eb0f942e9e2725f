#pragma once
// The charts of a run's curve.csv, drawn the way the people who read them are used to:
// %G_mm against gyrations on a log axis with N_ini, N_des and N_max marked and the Superpave
// limits of the gyration level (as SGC software prints it), height and pressure traces, and
// the quasi-static monitors (inertial number, kinetic energy to wall work).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hmadem/io/csv_reader.hpp"
#include "hmadem/io/lab_curve.hpp"

namespace hmadem::report {

// What the curve's `cycle` column counts for a protocol: "gyrations", "vibration cycles",
// "passes", or "cycle".
std::string cycleLabel(const std::string& protocol);

// %G_mm against the cycle clock: log x for the SGC (gyration 0 cannot be shown there), the
// laboratory curve as points when given, N_ini/N_des/N_max and the M 323 limits of the level
// whose gyration counts the run used. `id` names the chart's clip path.
std::string compactionCurveSvg(const io::CsvTable& curve, const nlohmann::json& summary,
                               const io::LabCurve* lab, const std::string& id);

// Columns of `curve` (those it has) against column `x`, one line each; log y when `logY`.
std::string traceSvg(const io::CsvTable& curve, const std::string& x, const std::string& xLabel,
                     const std::vector<std::string>& columns, const std::string& yLabel,
                     const std::string& title, bool logY, const std::string& id);

}  // namespace hmadem::report
