#pragma once
// The automatic time step: a safety factor times √(m/k) of the lightest particle against the
// stiffest contact it can have (the largest radii sum for laws whose stiffness grows with size).
// Leapfrog is stable for a single oscillator below 2√(m/k); a dense packing with ~6 contacts per
// particle and size-dependent stiffness needs a margin, hence the default 0.2 (cf. PFC's and
// YADE's PWaveTimeStep practice of 0.2–0.3).

#include "hmadem/engine/scene.hpp"

namespace hmadem {

inline constexpr double kDefaultTimeStepSafety = 0.2;

double criticalTimeStep(const Scene& scene, double safety = kDefaultTimeStepSafety);

}  // namespace hmadem
