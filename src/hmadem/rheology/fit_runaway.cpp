#include "hmadem/rheology/fit_runaway.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace hmadem::rheology {
namespace {

bool atBound(double value, double bound) {
  return std::abs(value - bound) <= 1e-6 * (1.0 + std::abs(bound));
}

std::string listTemperatures(const std::vector<double>& temperatures_C) {
  std::string text;
  for (std::size_t k = 0; k < temperatures_C.size(); ++k) {
    text += (k == 0                           ? ""
             : k + 1 == temperatures_C.size() ? " and "
                                              : ", ") +
            fmt::format("{:g}", temperatures_C[k]);
  }
  return text + " °C";
}

}  // namespace

std::vector<std::string> masterCurveRunaways(const MasterCurve& curve,
                                             const std::vector<double>& temperatures_C,
                                             double wlfLowestC2) {
  std::vector<std::string> found;
  const ShiftFunction& shift = curve.shift;
  if (shift.form == ShiftForm::Wlf && shift.coefficients.size() == 2) {
    const double c1 = shift.coefficients[0], c2 = shift.coefficients[1];
    double reach = 0.0;
    for (double t : temperatures_C) {
      reach = std::max(reach, std::abs(t - shift.referenceTemperature_C));
    }
    if (reach / c2 < kWlfLinearLimit) {
      found.push_back(fmt::format(
          "the WLF shift ran off to its linear limit (C1 = {:.3g}, C2 = {:.3g} K): over the "
          "tested {} it is the straight line log10 a_T = -{:.4g} (T - T_ref), so the data do not "
          "determine C1 and C2 apart and the fit says nothing about how a_T bends beyond them. "
          "Fit again with --shift polynomial or --shift arrhenius, or add test temperatures",
          c1, c2, listTemperatures(temperatures_C), c1 / c2));
    } else if (atBound(c2, wlfLowestC2)) {
      found.push_back(fmt::format(
          "the WLF shift put its pole (T_ref - C2 = {:.3g} °C) against the lowest tested "
          "temperature, the limit of its search: the data do not support the WLF form. Fit "
          "again with --shift polynomial or --shift arrhenius",
          shift.referenceTemperature_C - c2));
    }
  }
  const double values[4] = {curve.sigmoid.delta, curve.sigmoid.alpha, curve.sigmoid.beta,
                            curve.sigmoid.gamma};
  const char* names[4] = {"delta (the lower asymptote)", "alpha (the span of the asymptotes)",
                          "beta (the position of the inflection)", "gamma (the slope)"};
  for (int k = 0; k < 4; ++k) {
    for (double bound : {kSigmoidLowerBound[k], kSigmoidUpperBound[k]}) {
      if (atBound(values[k], bound)) {
        found.push_back(fmt::format(
            "the master curve's {} stopped at the limit of its search ({:g}): the data do not "
            "show enough of the sigmoid to fix it. Test over a wider range of temperatures or "
            "frequencies",
            names[k], bound));
      }
    }
  }
  return found;
}

std::vector<std::string> burgersRunaways(const double logParameters[4], const double logStarts[4],
                                         double span, double low_Hz, double high_Hz) {
  static const char* names[4] = {"E1 (the Maxwell spring)", "eta1 (the Maxwell dashpot, flow)",
                                 "E2 (the Kelvin spring)", "eta2 (the Kelvin dashpot)"};
  std::vector<std::string> found;
  for (int k = 0; k < 4; ++k) {
    const double offset = logParameters[k] - logStarts[k];
    if (std::abs(offset) < span * (1.0 - 1e-6)) continue;
    found.push_back(fmt::format(
        "the Burgers {} ran off towards {} (the limit of its search, e^{:g} times its start, "
        "{:.3g}): the master curve over {:g}–{:g} Hz does not show that element. Widen "
        "--frequency-window-Hz, or fit at a temperature nearer the data",
        names[k], offset > 0 ? "infinity" : "zero", offset > 0 ? span : -span,
        std::exp(logParameters[k]), low_Hz, high_Hz));
  }
  return found;
}

}  // namespace hmadem::rheology
