#pragma once
// Joint least-squares fit of the sigmoidal master curve (eq. 3.23) and of the shift factors
// (eq. 3.22) to dynamic modulus data at several temperatures, with Ceres Solver. The residual of
// a point is log10|E*|_measured − log10|E*|_curve(log10 f + log10 a_T(T)); every point weighs the
// same. Standard errors come from the Ceres covariance (J^T J)^-1 scaled by the residual variance;
// they are NaN when it cannot be computed or a parameter ran off (`runaways`). Ceres logs nothing
// to the terminal (logging_type SILENT; its glog messages: rheology/solver_log.hpp).

#include <string>
#include <vector>

#include "hmadem/rheology/dynamic_modulus_data.hpp"
#include "hmadem/rheology/fit_statistics.hpp"
#include "hmadem/rheology/master_curve.hpp"

namespace hmadem::rheology {

struct MasterCurveFitOptions {
  ShiftForm shift = ShiftForm::Wlf;      // None only for data at a single temperature
  double referenceTemperature_C = 20.0;  // T_ref, where log10 a_T = 0 (the document: 20 °C)
};

struct MasterCurvePointResidual {
  double temperature_C = 0.0;
  double frequency_Hz = 0.0;
  double log10ReducedFrequency_Hz = 0.0;  // log10 f + log10 a_T(T)
  double log10Measured_MPa = 0.0;
  double log10Fitted_MPa = 0.0;
  int line = 0;
};

struct MasterCurveFit {
  MasterCurve curve;
  double sigmoidStandardErrors[4] = {0, 0, 0, 0};  // delta, alpha, beta, gamma
  std::vector<double> shiftStandardErrors;         // one per shift coefficient
  FitStatistics statistics;
  std::vector<MasterCurvePointResidual> residuals;
  // Parameters that ran off to a degenerate limit or stopped at the search box, one sentence
  // each (fit_runaway.hpp); when any did, covarianceAvailable is false and the errors are NaN.
  std::vector<std::string> runaways;
};

// Checks the data first (checkDynamicModulusData) and throws InputError when the shift cannot be
// fitted: a shift with a single temperature, no shift with several temperatures, WLF with fewer
// than 3 temperatures, or fewer points than parameters + 1 (no degree of freedom for the errors).
MasterCurveFit fitMasterCurve(const DynamicModulusData& data, const MasterCurveFitOptions& options);

}  // namespace hmadem::rheology
