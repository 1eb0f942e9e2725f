// The vibratory protocol (protocol/vibratory_protocol.hpp) on 80 spheres: the head seated at the
// static pressure, then 0.1 s of vibration at 3600 vpm recorded every two cycles: rows at cycles
// 0, 2, 4, 6, two periods apart, the mean head pressure near the static pressure, the head's
// measures in range, and the run's end at the time (or at the stop height).

#include "protocol_run.hpp"

namespace hmadem::protocol {
namespace {

using testing_support::runSmall;
using testing_support::smallPacking;

std::string vibratoryScenario(const std::string& extra = "") {
  return smallPacking("vibratory", "diameter_mm = 50.0") +
         "[vibratory]\nstatic_pressure_kPa = 100.0\nvibration_force_N = 100.0\nspeed_vpm = "
         "3600.0\ntime_s = 0.1\nrecord_cycles = 2\n" +
         extra;
}

TEST(VibratoryProtocol, ARowEveryRecordCyclesUntilTheTime) {
  const auto run = runSmall("vibratory", vibratoryScenario());
  ASSERT_EQ(run.code, 0);
  const io::CsvTable& curve = run.curve;
  for (const char* column :
       {"max_pressure_kPa", "head_amplitude_mm", "lift_off_fraction", "kinetic_to_work"}) {
    EXPECT_TRUE(curve.has(column)) << column;
  }
  ASSERT_EQ(curve.rows(), 4u);
  const double period = 1.0 / 60.0, dt = run.summary["time_step_s"].get<double>();
  const auto& time = curve.column("time_s");
  double meanPressure = 0.0;
  for (std::size_t r = 0; r < curve.rows(); ++r) {
    EXPECT_EQ(curve.column("cycle")[r], 2.0 * static_cast<double>(r));
    if (r == 0) continue;
    EXPECT_NEAR(time[r] - time[r - 1], 2.0 * period, dt + 1e-12);
    // F_static over the area is 100 kPa; the vibration adds as much on average as it takes.
    // One window of two cycles also carries the head's change of momentum over it (m Δv / 2T:
    // up to 20 kPa while 80 spheres compact under it), so a row is checked to 25 kPa and the
    // mean of the rows, where those terms cancel out to the last window's, to 5 kPa below.
    EXPECT_NEAR(curve.column("pressure_kPa")[r], 100.0, 25.0);
    meanPressure += curve.column("pressure_kPa")[r] / static_cast<double>(curve.rows() - 1);
    EXPECT_GE(curve.column("max_pressure_kPa")[r], curve.column("pressure_kPa")[r]);
    EXPECT_GE(curve.column("head_amplitude_mm")[r], 0.0);
    EXPECT_GE(curve.column("lift_off_fraction")[r], 0.0);
    EXPECT_LE(curve.column("lift_off_fraction")[r], 1.0);
  }
  EXPECT_NEAR(meanPressure, 100.0, 5.0);
  // Seated at the static pressure within the preload tolerance before the vibration starts.
  EXPECT_TRUE(run.summary["vibratory"]["preloaded"].get<bool>());
  EXPECT_EQ(run.summary["stop_reason"], "time");
  EXPECT_EQ(run.summary["final"]["cycle"], 6);
  EXPECT_NEAR(run.summary["final"]["time_s"].get<double>(), 0.1, 1e-12);
  EXPECT_EQ(run.summary["start"]["height_mm"].get<double>(), curve.column("height_mm")[0]);
}

TEST(VibratoryProtocol, TheStopHeightEndsTheRunAtOnce) {
  const auto full = runSmall("vibratory-full", vibratoryScenario());
  ASSERT_EQ(full.code, 0);
  const auto& height = full.curve.column("height_mm");
  const double stop = 0.5 * (height[0] + height[1]);
  const auto run = runSmall("vibratory-stop",
                            vibratoryScenario("stop_height_mm = " + std::to_string(stop) + "\n"));
  ASSERT_EQ(run.code, 0);
  EXPECT_EQ(run.summary["stop_reason"], "height");
  ASSERT_EQ(run.curve.rows(), 2u);
  EXPECT_GT(run.curve.column("cycle")[1], 0.0);
  EXPECT_LT(run.curve.column("cycle")[1], 2.0);
  EXPECT_LE(run.curve.column("height_mm")[1], stop);
}

}  // namespace
}  // namespace hmadem::protocol
