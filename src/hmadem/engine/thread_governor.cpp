#include "hmadem/engine/thread_governor.hpp"

#include <omp.h>

#include <algorithm>

namespace hmadem {

void ThreadGovernor::beginStep() {
  const int max = omp_get_max_threads();
  if (max != requested_) {  // first step, or the caller set another count since the last step
    requested_ = max;
    chosen_ = max;
    window_ = Window::chosen;
    windowSum_ = 0.0;
    windowSteps_ = 0;
    period_ = kFirstPeriod;
    untilProbe_ = kFirstPeriod;
  }
  const int other = chosen_ == 1 ? requested_ : 1;
  current_ =
      !enabled_ || requested_ <= 1 ? requested_ : (window_ == Window::probe ? other : chosen_);
  if (current_ != max) omp_set_num_threads(current_);
  if (current_ < requested_) ++reducedSteps_;
  start_ = std::chrono::steady_clock::now();
}

void ThreadGovernor::endStep(bool rebuilt) {
  if (!enabled_ || requested_ <= 1) return;
  if (current_ != requested_) omp_set_num_threads(requested_);  // the caller's count outside steps
  account(std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(),
          rebuilt);
}

void ThreadGovernor::account(double seconds, bool rebuilt) {
  if (!enabled_ || requested_ <= 1) return;
  if (window_ == Window::chosen) --untilProbe_;
  if (rebuilt) return;
  windowSum_ += seconds;
  if (++windowSteps_ == kWindow) finishWindow();
}

void ThreadGovernor::finishWindow() {
  const double mean = windowSum_ / kWindow;
  windowSum_ = 0.0;
  windowSteps_ = 0;
  switch (window_) {
    case Window::chosen:
      chosenMean_ = mean;
      if (untilProbe_ <= 0) window_ = Window::probe;  // the next window runs the other count
      return;
    case Window::probe:
      if (mean < kMargin * chosenMean_) {  // faster than the window before: check the one after
        probeMean_ = mean;
        window_ = Window::confirm;
        return;
      }
      break;
    case Window::confirm:
      if (probeMean_ < kMargin * mean) {  // faster than both: keep it and probe back soon
        chosen_ = chosen_ == 1 ? requested_ : 1;
        chosenMean_ = probeMean_;
        window_ = Window::chosen;
        period_ = kFirstPeriod;
        untilProbe_ = period_;
        return;
      }
      chosenMean_ = mean;
      break;
  }
  window_ = Window::chosen;
  period_ = std::min<std::int64_t>(2 * period_, kMaxPeriod);
  untilProbe_ = period_;
}

}  // namespace hmadem
