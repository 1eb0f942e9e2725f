#include "hmadem/io/burgers_fit_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "hmadem/core/error.hpp"
#include "hmadem/io/svg_plot.hpp"

namespace hmadem::io {
namespace {

using Json = nlohmann::ordered_json;

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

std::ofstream openForWriting(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError({path, "", std::nullopt, "a writable file"}, "cannot write output");
  return out;
}

Json masterCurveJson(const BurgersFitReport& r) {
  const rheology::MasterCurveFit& m = *r.master;
  const auto& c = m.curve;
  Json j;
  j["form"] =
      "log10|E*|[MPa] = delta + alpha / (1 + exp(beta + gamma * log10(f_r[Hz]))), "
      "f_r = f * a_T (eq. 3.23 in reduced frequency)";
  j["delta"] = c.sigmoid.delta;
  j["alpha"] = c.sigmoid.alpha;
  j["beta"] = c.sigmoid.beta;
  j["gamma"] = c.sigmoid.gamma;
  j["reference_temperature_C"] = c.shift.referenceTemperature_C;
  Json shift;
  shift["form"] = rheology::shiftFormName(c.shift.form);
  const auto names = c.shift.coefficientNames();
  for (std::size_t k = 0; k < names.size(); ++k) shift[names[k]] = c.shift.coefficients[k];
  shift["log10_shift_factor_at_target"] = c.shift.log10At(r.targetTemperature_C);
  j["shift"] = shift;
  Json se;
  const char* sigmoidNames[4] = {"delta", "alpha", "beta", "gamma"};
  for (int k = 0; k < 4; ++k) se[sigmoidNames[k]] = number(m.sigmoidStandardErrors[k]);
  for (std::size_t k = 0; k < names.size(); ++k) se[names[k]] = number(m.shiftStandardErrors[k]);
  j["standard_errors"] = se;
  j["standard_errors_available"] = m.statistics.covarianceAvailable;
  j["r_squared"] = m.statistics.rSquared;
  j["residual_std_log10"] = m.statistics.residualStdDev;
  j["points"] = m.statistics.points;
  Json residuals = Json::array();
  for (const auto& p : m.residuals) {
    residuals.push_back({{"line", p.line},
                         {"temperature_C", p.temperature_C},
                         {"frequency_Hz", p.frequency_Hz},
                         {"log10_reduced_frequency_Hz", p.log10ReducedFrequency_Hz},
                         {"log10_modulus_measured_MPa", p.log10Measured_MPa},
                         {"log10_modulus_fitted_MPa", p.log10Fitted_MPa},
                         {"residual_log10", p.log10Measured_MPa - p.log10Fitted_MPa}});
  }
  j["residuals"] = residuals;
  return j;
}

Json burgersJson(const BurgersFitReport& r) {
  const rheology::BurgersFit& b = *r.burgers;
  const rheology::BurgersFitTarget& t = *r.target;
  const auto& p = b.parameters;
  Json j;
  j["E1_MPa"] = p.maxwellStiffness;
  j["eta1_MPa_s"] = p.maxwellViscosity;
  j["E2_MPa"] = p.kelvinStiffness;
  j["eta2_MPa_s"] = p.kelvinViscosity;
  j["relaxation_time_s"] = p.maxwellViscosity / p.maxwellStiffness;
  j["retardation_time_s"] = p.kelvinViscosity / p.kelvinStiffness;
  j["standard_errors"] = {{"E1_MPa", number(b.standardErrors[0])},
                          {"eta1_MPa_s", number(b.standardErrors[1])},
                          {"E2_MPa", number(b.standardErrors[2])},
                          {"eta2_MPa_s", number(b.standardErrors[3])}};
  j["standard_errors_available"] = b.statistics.covarianceAvailable;
  j["r_squared"] = b.statistics.rSquared;
  j["residual_std"] = b.statistics.residualStdDev;
  j["modulus_points"] = t.frequency_Hz.size();
  j["phase_points"] = t.phaseFrequency_Hz.size();
  Json residuals = Json::array();
  for (std::size_t i = 0; i < t.frequency_Hz.size(); ++i) {
    residuals.push_back({{"frequency_Hz", t.frequency_Hz[i]},
                         {"log10_modulus_master_MPa", t.log10Modulus_MPa[i]},
                         {"log10_modulus_burgers_MPa", b.fittedLog10Modulus_MPa[i]},
                         {"residual_log10", t.log10Modulus_MPa[i] - b.fittedLog10Modulus_MPa[i]}});
  }
  j["residuals"] = residuals;
  Json phase = Json::array();
  for (std::size_t i = 0; i < t.phaseFrequency_Hz.size(); ++i) {
    phase.push_back({{"frequency_Hz", t.phaseFrequency_Hz[i]},
                     {"phase_angle_measured_deg", t.phaseAngle_rad[i] * 180.0 / M_PI},
                     {"phase_angle_burgers_deg", b.fittedPhaseAngle_rad[i] * 180.0 / M_PI}});
  }
  j["phase_residuals"] = phase;
  return j;
}

}  // namespace

void writeFitJson(const BurgersFitReport& r, const std::string& path) {
  Json j;
  j["input"] = r.input;
  j["target_temperature_C"] = r.targetTemperature_C;
  j["frequency_window_Hz"] = {r.lowFrequency_Hz, r.highFrequency_Hz};
  j["warnings"] = r.warnings;
  j["solver_log"] = r.solverLog.empty() ? Json(nullptr) : Json(r.solverLog);
  j["burgers"] = burgersJson(r);
  j["master_curve"] = masterCurveJson(r);
  openForWriting(path) << j.dump(2) << "\n";
}

void writeBurgersToml(const BurgersFitReport& r, const std::string& command,
                      const std::string& path) {
  const auto& p = r.burgers->parameters;
  std::ofstream out = openForWriting(path);
  out << fmt::format(
      "# Burgers parameters of the mastic at {:g} °C (E1, eta1: Maxwell; E2, eta2: Kelvin),\n"
      "# eq. 3.16 fitted to the master curve over {:g}–{:g} Hz; R² = {:.5f}.\n"
      "# Made by: {}\n"
      "# Paste into a scenario file.\n"
      "[contact.burgers]\n"
      "E1_MPa = {:.6g}\neta1_MPa_s = {:.6g}\nE2_MPa = {:.6g}\neta2_MPa_s = {:.6g}\n",
      r.targetTemperature_C, r.lowFrequency_Hz, r.highFrequency_Hz, r.burgers->statistics.rSquared,
      command, p.maxwellStiffness, p.maxwellViscosity, p.kelvinStiffness, p.kelvinViscosity);
}

void writeFitSvg(const BurgersFitReport& r, const std::string& path) {
  const auto& curve = r.master->curve;
  const double tRef = curve.shift.referenceTemperature_C;
  SvgChart chart;
  chart.title(fmt::format("Dynamic modulus: data, master curve at {:g} °C, Burgers fit at {:g} °C",
                          tRef, r.targetTemperature_C));
  chart.xAxis("frequency (Hz); reduced frequency for shifted data and master curve", Scale::Log10);
  chart.yAxis("|E*| (MPa)", Scale::Log10);
  std::map<long, std::pair<std::vector<double>, std::vector<double>>> byTemperature;
  std::vector<double> shiftedX, shiftedY;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : r.master->residuals) {
    auto& [xs, ys] = byTemperature[std::lround(p.temperature_C * 10.0)];
    const double modulus = std::pow(10.0, p.log10Measured_MPa);
    xs.push_back(p.frequency_Hz);
    ys.push_back(modulus);
    shiftedX.push_back(std::pow(10.0, p.log10ReducedFrequency_Hz));
    shiftedY.push_back(modulus);
    lo = std::min(lo, p.log10ReducedFrequency_Hz);
    hi = std::max(hi, p.log10ReducedFrequency_Hz);
  }
  for (const auto& [key, series] : byTemperature) {
    chart.addPoints(fmt::format("data {:g} °C", static_cast<double>(key) / 10.0), series.first,
                    series.second);
  }
  if (curve.shift.form != rheology::ShiftForm::None) {
    chart.addPoints(fmt::format("shifted to {:g} °C", tRef), shiftedX, shiftedY);
  }
  std::vector<double> xs, ys;
  for (int i = 0; i <= 200; ++i) {
    const double x = lo - 1.0 + (hi - lo + 2.0) * i / 200.0;
    xs.push_back(std::pow(10.0, x));
    ys.push_back(std::pow(10.0, rheology::log10Modulus(curve.sigmoid, x)));
  }
  chart.addLine(fmt::format("master curve {:g} °C", tRef), xs, ys);
  const auto& t = *r.target;
  std::vector<double> master, burgers;
  for (std::size_t i = 0; i < t.frequency_Hz.size(); ++i) {
    master.push_back(std::pow(10.0, t.log10Modulus_MPa[i]));
    burgers.push_back(std::pow(10.0, r.burgers->fittedLog10Modulus_MPa[i]));
  }
  chart.addLine(fmt::format("master curve {:g} °C", r.targetTemperature_C), t.frequency_Hz, master);
  chart.addDashedLine(fmt::format("Burgers fit {:g} °C", r.targetTemperature_C), t.frequency_Hz,
                      burgers);
  chart.write(path);
}

}  // namespace hmadem::io
