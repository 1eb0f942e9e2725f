// The APA kneading protocol (protocol/kneading_protocol.hpp) on 80 spheres in an 80 × 40 mm box:
// plates laid and seated, then the wheel over them, one row per pass at the pass period (half
// the cycle of the speed setting, table 6.1), the mean plate height between the lowest and the
// highest plate, the wheel load carried by a plate of the row, and the end at the passes.

#include "protocol_run.hpp"

namespace hmadem::protocol {
namespace {

TEST(KneadingProtocol, OneRowPerPassWithTheWheelOnAPlate) {
  const auto run = testing_support::runSmall(
      "kneading", testing_support::smallPacking(
                      "kneading", "shape = \"box\"\nlength_mm = 80.0\nwidth_mm = 40.0") +
                      "[engine]\ninertial_mass_scale = 100.0\n"
                      "[kneading]\nplate_pressure_kPa = 300.0\npasses = 2\nseat_time_s = 0.02\n");
  ASSERT_EQ(run.code, 0);
  const io::CsvTable& curve = run.curve;
  for (const char* column : {"height_min_mm", "height_max_mm", "wheel_load_N", "loaded_plate"}) {
    EXPECT_TRUE(curve.has(column)) << column;
  }
  ASSERT_EQ(curve.rows(), 3u);
  const double pass = 0.5 * run.summary["kneading"]["cycle_period_s"].get<double>();
  const double dt = run.summary["time_step_s"].get<double>();
  const int plates = run.summary["kneading"]["plates"].get<int>();
  const auto& time = curve.column("time_s");
  for (std::size_t r = 0; r < curve.rows(); ++r) {
    EXPECT_EQ(curve.column("cycle")[r], static_cast<double>(r));
    EXPECT_LE(curve.column("height_min_mm")[r], curve.column("height_mm")[r]);
    EXPECT_GE(curve.column("height_max_mm")[r], curve.column("height_mm")[r]);
    EXPECT_GE(curve.column("loaded_plate")[r], 0.0);
    EXPECT_LT(curve.column("loaded_plate")[r], plates);
    if (r == 0) continue;
    EXPECT_NEAR(time[r] - time[r - 1], pass, dt + 1e-9);
    EXPECT_GT(curve.column("wheel_load_N")[r], 0.0);
  }
  EXPECT_LT(curve.column("height_mm").back(), curve.column("height_mm").front());
  EXPECT_EQ(run.summary["stop_reason"], "passes");
  EXPECT_EQ(run.summary["final"]["cycle"], 2);
  EXPECT_EQ(run.summary["final"]["height_min_mm"].get<double>(),
            curve.column("height_min_mm").back());
}

}  // namespace
}  // namespace hmadem::protocol
