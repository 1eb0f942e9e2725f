#pragma once
// Burgers parameters from a dynamic modulus curve at one temperature (section 3.5 of the founding
// document): nonlinear least squares, with Ceres Solver, on log10|E*| of eq. 3.16 and, when
// given, on the phase angle of eq. 3.13 (in radians, same weight). Positivity by
// parameterisation: the solver moves ln E1, ln η1, ln E2, ln η2. Frequencies are in Hz and
// enter the closed forms as ω = 2π f.

#include <string>
#include <vector>

#include "hmadem/rheology/burgers_model.hpp"
#include "hmadem/rheology/dynamic_modulus_data.hpp"
#include "hmadem/rheology/fit_statistics.hpp"
#include "hmadem/rheology/master_curve.hpp"

namespace hmadem::rheology {

struct BurgersFitTarget {
  std::vector<double> frequency_Hz;       // where log10|E*| is given
  std::vector<double> log10Modulus_MPa;   // log10|E*| in MPa
  std::vector<double> phaseFrequency_Hz;  // where a phase angle is given (may be empty)
  std::vector<double> phaseAngle_rad;
};

struct BurgersFit {
  // maxwellStiffness = E1 (MPa), maxwellViscosity = η1 (MPa·s), kelvinStiffness = E2 (MPa),
  // kelvinViscosity = η2 (MPa·s).
  BurgersParameters parameters;
  // Standard errors in the same order and units: σ_p = p · σ_ln p (first-order propagation).
  double standardErrors[4] = {0, 0, 0, 0};
  FitStatistics statistics;  // R² on log10|E*|; residualStdDev over all residuals
  std::vector<double> fittedLog10Modulus_MPa;  // at target.frequency_Hz
  std::vector<double> fittedPhaseAngle_rad;    // at target.phaseFrequency_Hz
  // Parameters that ran off to 0 or ∞ (the limits of the search), one sentence each
  // (fit_runaway.hpp); when any did, covarianceAvailable is false and the errors are NaN.
  std::vector<std::string> runaways;
};

// Fits E1, η1, E2, η2 to `target` from several starts and keeps the best. Needs at least five
// residuals (four parameters and one degree of freedom); throws InputError otherwise.
BurgersFit fitBurgers(const BurgersFitTarget& target);

// log10|E*| of the master curve at `temperature_C`, sampled log-uniformly with `perDecade` points
// per decade over [low_Hz, high_Hz], both ends included.
BurgersFitTarget sampleMasterCurve(const MasterCurve& curve, double temperature_C, double low_Hz,
                                   double high_Hz, int perDecade = 10);

// The target of the document's procedure (steps 6–7 of section 3.5): the master curve at
// `temperature_C` sampled as above, plus every measured phase angle of `data` moved to that
// temperature by time–temperature superposition (f · a_T(T_i) / a_T(T)) that falls inside the
// window.
BurgersFitTarget burgersTarget(const MasterCurve& curve, const DynamicModulusData& data,
                               double temperature_C, double low_Hz, double high_Hz,
                               int perDecade = 10);

inline double angularFrequency(double frequency_Hz) {
  return 2.0 * M_PI * frequency_Hz;
}

}  // namespace hmadem::rheology
