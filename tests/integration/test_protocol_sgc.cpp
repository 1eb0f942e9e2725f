// The Superpave gyratory protocol (protocol/sgc_protocol.hpp) on 80 spheres at 120 gyr/min:
// one curve row per gyration 0..N, a gyration period apart, the platen height falling, the mold
// tilted by the internal angle while it gyrates, the servo holding the pressure, N_ini, N_des and
// N_max in summary.json equal to their rows, and the stop height ending the run between
// gyrations with the whole gyration reported.

#include <cmath>

#include "protocol_run.hpp"

namespace hmadem::protocol {
namespace {

using testing_support::runSmall;
using testing_support::smallPacking;

std::string sgcScenario(const std::string& extra = "") {
  return smallPacking("sgc", "diameter_mm = 50.0") +
         "[sgc]\nspeed_rpm = 120.0\ngyrations = 3\nn_ini = 1\nn_des = 2\nn_max = 3\n"
         "target_inertial_number = 2e-2\n" +
         extra;
}

TEST(SgcProtocol, OneRowPerGyrationWhileThePlatenComesDown) {
  const auto run = runSmall("sgc", sgcScenario());
  ASSERT_EQ(run.code, 0);
  const io::CsvTable& curve = run.curve;
  ASSERT_EQ(curve.rows(), 4u);
  for (const char* column : {"air_voids_particles_pct", "inertial_number", "kinetic_to_work",
                             "mold_tilt_deg", "mastic_pressure_kPa"}) {
    EXPECT_TRUE(curve.has(column)) << column;
  }
  const double period = 60.0 / 120.0, dt = run.summary["time_step_s"].get<double>();
  const auto& cycle = curve.column("cycle");
  const auto& time = curve.column("time_s");
  const auto& height = curve.column("height_mm");
  for (std::size_t r = 0; r < curve.rows(); ++r) {
    EXPECT_EQ(cycle[r], static_cast<double>(r));
    if (r == 0) continue;
    // The gyration clock: each row within one time step of a period after the last.
    EXPECT_NEAR(time[r] - time[r - 1], period, dt + 1e-12);
    // The platen never rises by more than 1 µm from one gyration to the next.
    EXPECT_LE(height[r], height[r - 1] + 1e-3);
    // Tilted by the internal angle (1.25°, AASHTO T 312) once the ramp is over.
    EXPECT_NEAR(curve.column("mold_tilt_deg")[r], 1.25, 1e-6);
    EXPECT_NEAR(curve.column("pressure_kPa")[r], 600.0,
                0.1 * 600.0);  // the servo, mean of a gyration
    EXPECT_GT(curve.column("inertial_number")[r], 0.0);
    EXPECT_NEAR(curve.column("gmm_pct")[r] + curve.column("air_voids_pct")[r], 100.0, 1e-9);
  }
  EXPECT_EQ(curve.column("mold_tilt_deg")[0], 0.0);
  EXPECT_LT(height.back(), height.front());
  EXPECT_EQ(run.summary["stop_reason"], "gyrations");
  EXPECT_EQ(run.summary["final"]["cycle"], 3);
  EXPECT_TRUE(run.summary["sgc"]["preloaded"].get<bool>());
  for (const auto& [key, n] : {std::pair{"n_ini", 1}, {"n_des", 2}, {"n_max", 3}}) {
    EXPECT_EQ(run.summary[key]["cycle"], n) << key;
    EXPECT_EQ(run.summary[key]["height_mm"].get<double>(), height[static_cast<std::size_t>(n)])
        << key;
  }
}

TEST(SgcProtocol, TheStopHeightEndsTheRunBetweenGyrations) {
  const auto full = runSmall("sgc-full", sgcScenario());
  ASSERT_EQ(full.code, 0);
  const auto& height = full.curve.column("height_mm");
  // A height halfway through the second gyration's descent.
  const double stop = 0.5 * (height[1] + height[2]);
  const auto run =
      runSmall("sgc-stop", sgcScenario("stop_height_mm = " + std::to_string(stop) + "\n"));
  ASSERT_EQ(run.code, 0);
  EXPECT_EQ(run.summary["stop_reason"], "height");
  const auto& cycle = run.curve.column("cycle");
  ASSERT_EQ(run.curve.rows(), 3u);
  EXPECT_GT(cycle.back(), 1.0);
  EXPECT_LT(cycle.back(), 2.0);
  EXPECT_LE(run.curve.column("height_mm").back(), stop);
  EXPECT_EQ(run.summary["final"]["cycle"], 1);  // the whole gyrations done
  EXPECT_TRUE(run.summary["n_max"].is_null());
}

}  // namespace
}  // namespace hmadem::protocol
