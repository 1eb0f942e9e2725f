#pragma once
// How many OpenMP threads the kernels of a step use: the count the user asked for, or one when
// the machine is shared and the threads wait at every barrier for a core (two threads beside a
// busy process ran up to 20× slower than one). Results do not depend on the thread count (each
// particle gathers its forces in a fixed order), so the choice changes only the wall time.
//
// It times the steps (rebuild steps left out: they are long and irregular) in windows, and now and
// then runs a short window with the other count. A probe that wins is confirmed by one more window
// of the current count: the count changes only when the probe beat the windows both before and
// after it by kMargin (one window hit by a descheduled thread on an idle machine once sent it to
// one thread for hundreds of steps: bench/RESULTS.md). A probe that loses waits twice as long
// before the next one (up to kMaxPeriod steps), so a count 20× slower costs a few percent at most.

#include <chrono>
#include <cstdint>

namespace hmadem {

class ThreadGovernor {
 public:
  static constexpr int kWindow = 16;        // steps timed per window
  static constexpr int kFirstPeriod = 256;  // steps between probes after a change
  static constexpr int kMaxPeriod = 8192;   // longest wait between probes
  static constexpr double kMargin = 0.9;  // a probe wins when its mean is below 0.9 × the other's

  void setEnabled(bool enabled) { enabled_ = enabled; }
  bool enabled() const { return enabled_; }

  // Sets the thread count of this step (omp_set_num_threads) and starts its clock.
  void beginStep();
  // Stops the clock; a step that rebuilt the neighbour list is not counted.
  void endStep(bool rebuilt);
  // endStep with the step's wall time given (s): the rule itself, for tests.
  void account(double seconds, bool rebuilt);

  // The count this step used and the count the user asked for.
  int threads() const { return current_; }
  int requested() const { return requested_; }
  // Steps run with fewer threads than requested (for reports).
  std::uint64_t reducedSteps() const { return reducedSteps_; }

 private:
  void finishWindow();

  bool enabled_ = true;
  int requested_ = 0;  // omp_get_max_threads() outside the steps: the caller's count
  int current_ = 0;    // count of this step
  int chosen_ = 0;     // the count currently preferred
  enum class Window { chosen, probe, confirm };
  Window window_ = Window::chosen;  // what the window being timed runs
  double chosenMean_ = 0.0;         // mean step time of the last window of the chosen count (s)
  double probeMean_ = 0.0;          // the winning probe's mean, while its confirmation runs (s)
  double windowSum_ = 0.0;
  int windowSteps_ = 0;
  std::int64_t untilProbe_ = kFirstPeriod;
  std::int64_t period_ = kFirstPeriod;
  std::uint64_t reducedSteps_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hmadem
