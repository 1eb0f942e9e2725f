// The thread governor's rule (engine/thread_governor.hpp) fed with step times: it keeps two
// threads on an idle machine through a single slow window, and goes to one thread, and back, when
// one is really faster. Exact: the rule is integer counting and comparisons of the given times.
#include <gtest/gtest.h>
#include <omp.h>

#include <functional>

#include "hmadem/engine/thread_governor.hpp"

namespace hmadem {
namespace {

// Runs `steps` steps; `seconds(step, threads)` is the wall time of a step run with that many
// threads. Returns the steps run with one thread.
std::uint64_t run(ThreadGovernor& governor, int steps,
                  const std::function<double(int, int)>& seconds) {
  const std::uint64_t before = governor.reducedSteps();
  for (int step = 0; step < steps; ++step) {
    governor.beginStep();
    const int threads = governor.threads();
    governor.account(seconds(step, threads), false);
    omp_set_num_threads(governor.requested());
  }
  return governor.reducedSteps() - before;
}

class ThreadGovernorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_ = omp_get_max_threads();
    omp_set_num_threads(2);
  }
  void TearDown() override { omp_set_num_threads(saved_); }
  int saved_ = 1;
};

TEST_F(ThreadGovernorTest, IdleMachineKeepsTwoThreadsThroughOneSlowWindow) {
  ThreadGovernor governor;
  // Two threads 1.0 ms, one thread 1.7 ms (the idle 5,000-sphere figures); steps 240-255, the
  // window before the first probe, are hit by a descheduled thread (3 ms).
  const auto idle = [](int step, int threads) {
    if (threads == 1) return 1.7e-3;
    return step >= 240 && step < 256 ? 3.0e-3 : 1.0e-3;
  };
  const std::uint64_t reduced = run(governor, 3000, idle);
  // Only the probes run one thread: 16 steps each at 256, 512, 1024 and 2048 steps apart at most.
  EXPECT_LE(reduced, 4u * ThreadGovernor::kWindow);
  EXPECT_EQ(governor.threads(), 2);
}

TEST_F(ThreadGovernorTest, SharedMachineGoesToOneThreadAndBack) {
  ThreadGovernor governor;
  // Another process wants a core for the first 2,000 steps: two threads 3 ms, one thread 1 ms.
  const auto shared = [](int step, int threads) {
    if (step < 2000) return threads == 1 ? 1.0e-3 : 3.0e-3;
    return threads == 1 ? 1.7e-3 : 1.0e-3;
  };
  const std::uint64_t loaded = run(governor, 2000, shared);
  EXPECT_GE(loaded, 2000u - 256u - 3u * ThreadGovernor::kWindow);  // one thread soon after step 256
  EXPECT_EQ(governor.threads(), 1);
  // The machine is idle again: back to two threads at the next probe (256 steps after the switch
  // at most, then the probes of two threads doubling).
  const auto reducedBefore = governor.reducedSteps();
  run(governor, 3000, [&](int step, int threads) { return shared(step + 2000, threads); });
  EXPECT_EQ(governor.threads(), 2);
  EXPECT_LE(governor.reducedSteps() - reducedBefore, 2u * 256u + 8u * ThreadGovernor::kWindow);
}

TEST_F(ThreadGovernorTest, DisabledAlwaysUsesTheRequestedCount) {
  ThreadGovernor governor;
  governor.setEnabled(false);
  EXPECT_EQ(run(governor, 1000, [](int, int threads) { return threads == 1 ? 1e-3 : 9e-3; }), 0u);
}

}  // namespace
}  // namespace hmadem
