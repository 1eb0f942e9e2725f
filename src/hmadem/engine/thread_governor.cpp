#include "hmadem/engine/thread_governor.hpp"

#include <omp.h>

#include <algorithm>

namespace hmadem {

void ThreadGovernor::beginStep() {
  const int max = omp_get_max_threads();
  if (max != requested_) {  // first step, or the caller set another count since the last step
    requested_ = max;
    chosen_ = max;
    probing_ = false;
    windowSum_ = 0.0;
    windowSteps_ = 0;
    period_ = kFirstPeriod;
    untilProbe_ = kFirstPeriod;
  }
  current_ = !enabled_ || requested_ <= 1 ? requested_
                                          : (probing_ ? (chosen_ == 1 ? requested_ : 1) : chosen_);
  if (current_ != max) omp_set_num_threads(current_);
  if (current_ < requested_) ++reducedSteps_;
  start_ = std::chrono::steady_clock::now();
}

void ThreadGovernor::endStep(bool rebuilt) {
  if (!enabled_ || requested_ <= 1) return;
  if (current_ != requested_) omp_set_num_threads(requested_);  // the caller's count outside steps
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (!probing_) --untilProbe_;
  if (rebuilt) return;
  windowSum_ += seconds;
  if (++windowSteps_ == kWindow) finishWindow();
}

void ThreadGovernor::finishWindow() {
  const double mean = windowSum_ / kWindow;
  windowSum_ = 0.0;
  windowSteps_ = 0;
  if (!probing_) {
    chosenMean_ = mean;
    if (untilProbe_ <= 0) probing_ = true;  // the next window runs the other count
    return;
  }
  probing_ = false;
  if (mean < chosenMean_) {  // the other count was faster: keep it and probe back soon
    chosen_ = chosen_ == 1 ? requested_ : 1;
    chosenMean_ = mean;
    period_ = kFirstPeriod;
  } else {
    period_ = std::min<std::int64_t>(2 * period_, kMaxPeriod);
  }
  untilProbe_ = period_;
}

}  // namespace hmadem
