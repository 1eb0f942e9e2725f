#pragma once
// The sigmoidal dynamic modulus master curve (eq. 3.23 of the founding document) and the
// horizontal shift factors of time–temperature superposition (eq. 3.22).
//
// Conventions, used by the fitter, fit.json and the docs alike:
//   log10|E*| [MPa] = delta + alpha / (1 + exp(beta + gamma · log10 f_r [Hz]))
//   f_r = f · a_T(T),  log10 a_T(T_ref) = 0.
// Eq. 3.23 is written in reduced time t_r = 1/f_r, so its λ is −gamma; gamma < 0 for a material
// that stiffens with frequency. delta is the lower asymptote, delta + alpha the upper one.
// The functions are templates so that Ceres can differentiate them automatically.

#include <cmath>
#include <string>
#include <vector>

namespace hmadem::rheology {

struct SigmoidMasterCurve {
  double delta = 0.0;  // log10 of the lower asymptote of |E*| in MPa
  double alpha = 0.0;  // span between the asymptotes, decades of MPa
  double beta = 0.0;   // position of the inflection
  double gamma = 0.0;  // slope parameter per decade of reduced frequency (< 0)
};

template <typename T>
T sigmoidLog10Modulus(const T* sigmoid, const T& log10ReducedFrequency_Hz) {
  using std::exp;
  return sigmoid[0] + sigmoid[1] / (1.0 + exp(sigmoid[2] + sigmoid[3] * log10ReducedFrequency_Hz));
}

inline double log10Modulus(const SigmoidMasterCurve& curve, double log10ReducedFrequency_Hz) {
  const double s[4] = {curve.delta, curve.alpha, curve.beta, curve.gamma};
  return sigmoidLog10Modulus(s, log10ReducedFrequency_Hz);
}

enum class ShiftForm {
  None,  // a single temperature: no shift, the curve is only valid at that temperature
  Wlf,  // log10 a_T = −C1 (T − T_ref) / (C2 + T − T_ref)          (Williams–Landel–Ferry)
  Arrhenius,   // log10 a_T = Ea / (R ln 10) · (1/T − 1/T_ref), T in K     (Ea in kJ/mol)
  Polynomial,  // log10 a_T = a1 (T − T_ref) + a2 (T − T_ref)²             (MEPDG-style, °C)
};

std::string shiftFormName(ShiftForm form);
// Number of coefficients of the form (Polynomial: its degree, 1 or 2, is chosen by the fitter).
int shiftCoefficientCount(ShiftForm form, int polynomialDegree = 2);

inline constexpr double kGasConstant_J_per_molK = 8.314462618;
inline constexpr double kCelsiusToKelvin = 273.15;

template <typename T>
T log10ShiftFactor(ShiftForm form, const T* c, int count, double temperature_C,
                   double referenceTemperature_C) {
  const double dT = temperature_C - referenceTemperature_C;
  switch (form) {
    case ShiftForm::Wlf:
      return -c[0] * dT / (c[1] + dT);
    case ShiftForm::Arrhenius: {
      const double inverse = 1.0 / (temperature_C + kCelsiusToKelvin) -
                             1.0 / (referenceTemperature_C + kCelsiusToKelvin);
      return c[0] * (1e3 / (kGasConstant_J_per_molK * std::log(10.0)) * inverse);
    }
    case ShiftForm::Polynomial:
      return count > 1 ? c[0] * dT + c[1] * (dT * dT) : c[0] * dT;
    case ShiftForm::None:
      break;
  }
  return T(0.0);
}

// A shift function with its fitted coefficients (WLF: C1, C2; Arrhenius: Ea_kJ_per_mol;
// Polynomial: a1[, a2]).
struct ShiftFunction {
  ShiftForm form = ShiftForm::None;
  double referenceTemperature_C = 20.0;
  std::vector<double> coefficients;

  double log10At(double temperature_C) const {
    if (coefficients.empty()) return 0.0;
    return log10ShiftFactor(form, coefficients.data(), static_cast<int>(coefficients.size()),
                            temperature_C, referenceTemperature_C);
  }
  // Names of the coefficients as written in fit.json.
  std::vector<std::string> coefficientNames() const;
};

// The master curve at any temperature: |E*| at frequency f and temperature T.
struct MasterCurve {
  SigmoidMasterCurve sigmoid;
  ShiftFunction shift;

  double log10Modulus_MPa(double frequency_Hz, double temperature_C) const {
    return log10Modulus(sigmoid, std::log10(frequency_Hz) + shift.log10At(temperature_C));
  }
};

}  // namespace hmadem::rheology
