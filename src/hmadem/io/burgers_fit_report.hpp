#pragma once
// The outputs of `hmadem fit-burgers`: fit.json (the contract below), burgers.toml (a
// `[contact.burgers]` table to paste into a scenario) and fit.svg (data, shifted data, master
// curves and the Burgers fit).
//
// fit.json keys: input, target_temperature_C, frequency_window_Hz [low, high], warnings [...],
//   solver_log (file name of Ceres' own messages, or null),
//   master_curve {form, delta, alpha, beta, gamma, reference_temperature_C,
//                 shift {form, coefficients by name (C1, C2 | activation_energy_kJ_per_mol |
//                 a1, a2), log10_shift_factor_at_target}, standard_errors {same names},
//                 standard_errors_available,
//                 r_squared, residual_std_log10, points, residuals [{line, temperature_C,
//                 frequency_Hz, log10_reduced_frequency_Hz, log10_modulus_measured_MPa,
//                 log10_modulus_fitted_MPa, residual_log10}]},
//   burgers {E1_MPa, eta1_MPa_s, E2_MPa, eta2_MPa_s, relaxation_time_s, retardation_time_s,
//            standard_errors {E1_MPa, ...}, standard_errors_available, r_squared,
//            residual_std, modulus_points,
//            phase_points, residuals [{frequency_Hz, log10_modulus_master_MPa,
//            log10_modulus_burgers_MPa, residual_log10}], phase_residuals [{frequency_Hz,
//            phase_angle_measured_deg, phase_angle_burgers_deg}]}.
// Standard errors are null, and standard_errors_available false, where the covariance is not
// available (rank-deficient Jacobian) or a parameter ran off to a limit (the warnings say which).

#include <string>
#include <vector>

#include "hmadem/rheology/burgers_fit.hpp"
#include "hmadem/rheology/dynamic_modulus_data.hpp"
#include "hmadem/rheology/master_curve_fit.hpp"

namespace hmadem::io {

struct BurgersFitReport {
  std::string input;
  double targetTemperature_C = 0.0;
  double lowFrequency_Hz = 0.0, highFrequency_Hz = 0.0;
  std::vector<std::string> warnings;
  const rheology::DynamicModulusData* data = nullptr;
  const rheology::MasterCurveFit* master = nullptr;
  const rheology::BurgersFitTarget* target = nullptr;
  const rheology::BurgersFit* burgers = nullptr;
  std::string solverLog;  // file name of Ceres' messages in the output folder, empty: none
};

void writeFitJson(const BurgersFitReport& report, const std::string& path);
void writeBurgersToml(const BurgersFitReport& report, const std::string& command,
                      const std::string& path);
void writeFitSvg(const BurgersFitReport& report, const std::string& path);

}  // namespace hmadem::io
