// The APA wheel schedule over the kneading plate row (chapter 6 of the founding document, figures
// 6.5-6.6, table 6.1): exactly one plate carries the wheel load at any instant, the wheel crosses
// plates 0 → n−1 on forward passes and n−1 → 0 on backward passes, each plate is under the wheel
// for period / (2n) per pass, a cycle (two passes) lasts the table 6.1 period, and before the
// wheel starts every plate carries the seating load only.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hmadem/control/kneading_row.hpp"

namespace hmadem::control {
namespace {

TEST(ApaWheel, Table61Periods) {
  EXPECT_EQ(apaCyclePeriod_s(10), 3.0);
  EXPECT_EQ(apaCyclePeriod_s(20), 1.5);
  EXPECT_EQ(apaCyclePeriod_s(30), 1.0);
  EXPECT_EQ(apaCyclePeriod_s(40), 0.75);
  EXPECT_EQ(apaCyclePeriod_s(50), 0.6);
  EXPECT_FALSE(apaCyclePeriod_s(35).has_value());
  EXPECT_FALSE(apaCyclePeriod_s(0).has_value());
}

KneadingRow row(int plates, double period, double start) {
  std::vector<KneadingPlate> p(static_cast<std::size_t>(plates));
  for (int i = 0; i < plates; ++i)
    p[static_cast<std::size_t>(i)].face = static_cast<std::size_t>(i);
  KneadingRowParameters parameters;
  parameters.wheelLoad_N = 1143.0;
  parameters.restLoad_N = 9.5;
  parameters.seatLoad_N = 20.0;
  parameters.plateArea_m2 = 0.01905 * 0.1;
  parameters.wheel.cyclePeriod_s = period;
  parameters.wheel.startTime_s = start;
  return KneadingRow(std::move(p), parameters);
}

TEST(ApaWheel, LoadsOnePlateAtATimeInOrderAndPeriod) {
  for (const double period : {1.0, 0.6, 3.0}) {
    constexpr int kPlates = 16;
    constexpr double kStart = 0.25;
    const KneadingRow r = row(kPlates, period, kStart);
    const double sample = period / (2.0 * kPlates) / 1000.0;  // 1000 samples per plate
    std::vector<int> order;
    std::vector<double> durations;
    int current = -1;
    double since = 0.0;
    for (double t = kStart + 0.5 * sample; t < kStart + 2.0 * period; t += sample) {
      int loaded = -1, count = 0;
      for (int i = 0; i < kPlates; ++i) {
        const double load = r.targetLoad_N(i, t);
        if (load == 1143.0) {
          loaded = i;
          ++count;
        } else {
          ASSERT_EQ(load, 9.5) << "plate " << i << " at t = " << t;
        }
      }
      ASSERT_EQ(count, 1) << "exactly one plate under the wheel at t = " << t;
      // A new stretch when the plate changes or a pass ends (the wheel turns on the end plate).
      const bool passEnds = r.parameters().wheel.pass(t) != r.parameters().wheel.pass(t - sample);
      if (loaded != current || passEnds) {
        if (current >= 0) durations.push_back(t - since);
        order.push_back(loaded);
        current = loaded;
        since = t;
      }
    }
    durations.push_back(kStart + 2.0 * period - since);
    ASSERT_EQ(order.size(), 4u * kPlates) << "two cycles are four passes over 16 plates";
    for (int pass = 0; pass < 4; ++pass) {
      for (int k = 0; k < kPlates; ++k) {
        const int expected = pass % 2 == 0 ? k : kPlates - 1 - k;
        EXPECT_EQ(order[static_cast<std::size_t>(pass * kPlates + k)], expected)
            << "pass " << pass << ", position " << k;
      }
    }
    for (double d : durations) {
      EXPECT_NEAR(d, period / (2.0 * kPlates), 1.5 * sample);  // within the sampling step
    }
    EXPECT_EQ(r.parameters().wheel.pass(kStart + 2.0 * period + 1e-9), 4);
  }
}

TEST(ApaWheel, NoPlateLoadedBeforeTheWheelStarts) {
  const KneadingRow r = row(16, 1.0, 0.5);
  for (double t = 0.0; t < 0.5; t += 0.01) {
    for (int i = 0; i < 16; ++i) EXPECT_EQ(r.targetLoad_N(i, t), 20.0);  // seating load only
  }
}

}  // namespace
}  // namespace hmadem::control
