// The warnings of a run are counted by kind (the first of each is the one echoed), keep the key
// to change, and come out in summary.json and in the closing line as they happened.

#include <gtest/gtest.h>

#include "hmadem/io/run_warnings.hpp"

namespace hmadem::io {
namespace {

TEST(RunWarnings, CountsByKindAndFlagsTheFirstOfEach) {
  RunWarnings w;
  EXPECT_EQ(w.count(), 0);
  EXPECT_EQ(w.summaryLine(), "no warnings");
  EXPECT_TRUE(w.add("quasi_static", "sgc.target_inertial_number", "gyration 1 ..."));
  EXPECT_FALSE(w.add("quasi_static", "sgc.target_inertial_number", "gyration 2 ..."));
  EXPECT_TRUE(w.add("impossible_density", "mix.cutoff_mm", "183 % of G_mm"));
  EXPECT_FALSE(w.add("quasi_static", "sgc.target_inertial_number", "gyration 3 ..."));
  EXPECT_EQ(w.count(), 4);
  EXPECT_EQ(w.count("quasi_static"), 3);
  EXPECT_EQ(w.count("impossible_density"), 1);
  EXPECT_EQ(w.count("not_settled"), 0);
  ASSERT_EQ(w.kinds().size(), 2u);
  EXPECT_EQ(w.kinds()[0].first, "gyration 1 ...");  // the first message is kept
}

TEST(RunWarnings, JsonAndSummaryLine) {
  RunWarnings w;
  w.add("quasi_static", "sgc.target_inertial_number", "a");
  w.add("quasi_static", "sgc.target_inertial_number", "b");
  w.add("not_settled", "settle.max_time_s", "c");
  const nlohmann::json j = w.toJson();
  EXPECT_EQ(j["count"], 3);
  ASSERT_EQ(j["kinds"].size(), 2u);
  EXPECT_EQ(j["kinds"][0]["kind"], "quasi_static");
  EXPECT_EQ(j["kinds"][0]["key"], "sgc.target_inertial_number");
  EXPECT_EQ(j["kinds"][0]["count"], 2);
  EXPECT_EQ(j["kinds"][1]["first"], "c");
  EXPECT_EQ(w.summaryLine(),
            "3 warnings: quasi_static x2 (change sgc.target_inertial_number), not_settled x1 "
            "(change settle.max_time_s)");
  RunWarnings one;
  one.add("not_settled", "settle.max_time_s", "c");
  EXPECT_EQ(one.summaryLine(), "1 warning: not_settled x1 (change settle.max_time_s)");
}

}  // namespace
}  // namespace hmadem::io
