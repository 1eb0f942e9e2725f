#include "hmadem/rheology/master_curve_fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "hmadem/core/error.hpp"
#include "hmadem/rheology/fit_runaway.hpp"

namespace hmadem::rheology {
namespace {

struct ShiftedSigmoidResidual {
  double log10Frequency_Hz, temperature_C, referenceTemperature_C, log10Measured_MPa;
  ShiftForm form;
  int count;
  template <typename T>
  bool operator()(const T* sigmoid, const T* shift, T* residual) const {
    const T x = T(log10Frequency_Hz) +
                log10ShiftFactor(form, shift, count, temperature_C, referenceTemperature_C);
    residual[0] = T(log10Measured_MPa) - sigmoidLog10Modulus(sigmoid, x);
    return true;
  }
};

struct SigmoidResidual {
  double log10Frequency_Hz, log10Measured_MPa;
  template <typename T>
  bool operator()(const T* sigmoid, T* residual) const {
    residual[0] = T(log10Measured_MPa) - sigmoidLog10Modulus(sigmoid, T(log10Frequency_Hz));
    return true;
  }
};

struct Trial {
  double sigmoid[4];
  std::vector<double> shift;
  double cost = INFINITY;
  int iterations = 0;
};

// Builds the least-squares problem for one shift form; `trial` holds the start and the result.
std::unique_ptr<ceres::Problem> buildProblem(const DynamicModulusData& data, ShiftForm form,
                                             double referenceTemperature_C, double minTemperature_C,
                                             Trial& trial) {
  auto problem = std::make_unique<ceres::Problem>();
  const int count = static_cast<int>(trial.shift.size());
  for (const auto& p : data.points) {
    const double lf = std::log10(p.frequency_Hz), lm = std::log10(p.modulus_MPa);
    if (count == 0) {
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<SigmoidResidual, 1, 4>(new SigmoidResidual{lf, lm}),
          nullptr, trial.sigmoid);
      continue;
    }
    auto* functor =
        new ShiftedSigmoidResidual{lf, p.temperature_C, referenceTemperature_C, lm, form, count};
    ceres::CostFunction* cost =
        count == 1 ? static_cast<ceres::CostFunction*>(
                         new ceres::AutoDiffCostFunction<ShiftedSigmoidResidual, 1, 4, 1>(functor))
                   : new ceres::AutoDiffCostFunction<ShiftedSigmoidResidual, 1, 4, 2>(functor);
    problem->AddResidualBlock(cost, nullptr, trial.sigmoid, trial.shift.data());
  }
  // alpha > 0 removes the mirror solution (alpha, gamma) ↔ (−alpha, −gamma) of eq. 3.23.
  // Bounds keep exp() of eq. 3.23 finite while the solver explores: |E*| between 1e-5 and 1e10
  // MPa, a slope of at most 5 per decade (real mixtures and mastics: 0.3–1.5), gamma ≤ 0 (the
  // material stiffens with frequency).
  for (int k = 0; k < 4; ++k) {
    problem->SetParameterLowerBound(trial.sigmoid, k, kSigmoidLowerBound[k]);
    problem->SetParameterUpperBound(trial.sigmoid, k, kSigmoidUpperBound[k]);
  }
  if (form == ShiftForm::Wlf) {
    // C2 + T − T_ref must stay positive over the data, or a_T has a pole inside it.
    problem->SetParameterLowerBound(trial.shift.data(), 1,
                                    referenceTemperature_C - minTemperature_C + 1.0);
  }
  return problem;
}

void solve(ceres::Problem& problem, Trial& trial) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  options.max_num_iterations = 500;
  options.function_tolerance = 1e-14;
  options.parameter_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  trial.cost = summary.IsSolutionUsable() ? summary.final_cost : INFINITY;
  trial.iterations = static_cast<int>(summary.iterations.size());
}

Trial bestOf(const DynamicModulusData& data, ShiftForm form, double referenceTemperature_C,
             double minTemperature_C, std::vector<Trial> starts) {
  Trial best;
  for (Trial& trial : starts) {
    auto problem = buildProblem(data, form, referenceTemperature_C, minTemperature_C, trial);
    solve(*problem, trial);
    if (trial.cost < best.cost) best = trial;
  }
  return best;
}

}  // namespace

MasterCurveFit fitMasterCurve(const DynamicModulusData& data,
                              const MasterCurveFitOptions& options) {
  checkDynamicModulusData(data);
  const std::vector<double> temperatures = data.temperatures();
  const int nT = static_cast<int>(temperatures.size());
  const double tRef = options.referenceTemperature_C;
  if (nT == 1 && options.shift != ShiftForm::None) {
    throw InputError({data.source, "temperature_C", std::nullopt, "two or more test temperatures"},
                     "a " + shiftFormName(options.shift) +
                         " shift was requested but the data has a single temperature");
  }
  if (nT > 1 && options.shift == ShiftForm::None) {
    throw InputError({data.source, "--shift", std::nullopt, "wlf, arrhenius or polynomial"},
                     "data at several temperatures needs a shift function");
  }
  if (options.shift == ShiftForm::Wlf && nT < 3) {
    throw InputError({data.source, "--shift", std::nullopt, "3 or more temperatures for wlf"},
                     "WLF has two coefficients and needs three temperatures; use arrhenius");
  }
  const int degree = std::min(2, nT - 1);
  const int shiftCount = shiftCoefficientCount(options.shift, degree);
  const std::size_t parameters = 4 + static_cast<std::size_t>(shiftCount);
  if (data.points.size() <= parameters) {
    throw InputError({data.source, "dynamic_modulus_MPa", std::nullopt,
                      "at least " + std::to_string(parameters + 1) + " data points"},
                     "only " + std::to_string(data.points.size()) + " points for " +
                         std::to_string(parameters) + " master-curve parameters");
  }

  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : data.points) {
    lo = std::min(lo, std::log10(p.modulus_MPa));
    hi = std::max(hi, std::log10(p.modulus_MPa));
  }
  // Stage 1: polynomial shift (or none), robust from a generic start; several sigmoid shapes.
  std::vector<Trial> starts;
  for (double gamma : {-0.3, -0.6, -1.0}) {
    Trial t{{lo - 0.5, hi - lo + 1.0, 0.0, gamma}, {}, INFINITY, 0};
    if (nT > 1) t.shift = degree == 2 ? std::vector<double>{-0.1, 0.0} : std::vector<double>{-0.1};
    starts.push_back(t);
  }
  const ShiftForm stage1Form = nT > 1 ? ShiftForm::Polynomial : ShiftForm::None;
  Trial best = bestOf(data, stage1Form, tRef, temperatures.front(), starts);

  // Stage 2: WLF or Arrhenius started from the polynomial's slope and curvature at T_ref.
  if (options.shift == ShiftForm::Wlf || options.shift == ShiftForm::Arrhenius) {
    const double a1 = best.shift[0], a2 = best.shift.size() > 1 ? best.shift[1] : 0.0;
    std::vector<Trial> next;
    if (options.shift == ShiftForm::Wlf) {
      const double c2Min = tRef - temperatures.front() + 1.0;
      std::vector<double> c2s = {100.0, 200.0, 50.0};
      if (a2 > 0.0 && -a1 / a2 > c2Min) c2s.insert(c2s.begin(), -a1 / a2);
      for (double c2 : c2s) {
        c2 = std::max(c2, c2Min + 1.0);
        next.push_back({{best.sigmoid[0], best.sigmoid[1], best.sigmoid[2], best.sigmoid[3]},
                        {-a1 * c2, c2},
                        INFINITY,
                        0});
      }
    } else {
      const double tRefK = tRef + kCelsiusToKelvin;
      const double perKJ = 1e3 / (kGasConstant_J_per_molK * std::log(10.0));
      next.push_back({{best.sigmoid[0], best.sigmoid[1], best.sigmoid[2], best.sigmoid[3]},
                      {-a1 * tRefK * tRefK / perKJ},
                      INFINITY,
                      0});
    }
    best = bestOf(data, options.shift, tRef, temperatures.front(), next);
  }

  MasterCurveFit fit;
  fit.curve.sigmoid = {best.sigmoid[0], best.sigmoid[1], best.sigmoid[2], best.sigmoid[3]};
  fit.curve.shift = {nT > 1 ? options.shift : ShiftForm::None, tRef, best.shift};
  const std::size_t n = data.points.size();
  fit.statistics.points = n;
  fit.statistics.parameters = parameters;
  fit.statistics.solverIterations = best.iterations;
  std::vector<double> measured, fitted;
  for (const auto& p : data.points) {
    MasterCurvePointResidual r;
    r.temperature_C = p.temperature_C;
    r.frequency_Hz = p.frequency_Hz;
    r.log10ReducedFrequency_Hz =
        std::log10(p.frequency_Hz) + fit.curve.shift.log10At(p.temperature_C);
    r.log10Measured_MPa = std::log10(p.modulus_MPa);
    r.log10Fitted_MPa = log10Modulus(fit.curve.sigmoid, r.log10ReducedFrequency_Hz);
    r.line = p.line;
    measured.push_back(r.log10Measured_MPa);
    fitted.push_back(r.log10Fitted_MPa);
    fit.residuals.push_back(r);
  }
  fit.statistics.rSquared = rSquared(measured, fitted);
  const double variance = 2.0 * best.cost / static_cast<double>(n - parameters);
  fit.statistics.residualStdDev = std::sqrt(variance);

  // Covariance at the optimum: rebuild the problem there (no solve) and ask Ceres.
  Trial at = best;
  auto problem = buildProblem(data, fit.curve.shift.form, tRef, temperatures.front(), at);
  ceres::Covariance::Options covOptions;
  covOptions.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(covOptions);
  std::vector<const double*> blocks = {at.sigmoid};
  if (!at.shift.empty()) blocks.push_back(at.shift.data());
  std::vector<std::pair<const double*, const double*>> pairs;
  for (const double* a : blocks)
    for (const double* b : blocks) pairs.emplace_back(a, b);
  fit.shiftStandardErrors.assign(at.shift.size(), NAN);
  if (covariance.Compute(pairs, problem.get())) {
    std::vector<double> matrix(parameters * parameters);
    if (covariance.GetCovarianceMatrix(blocks, matrix.data())) {
      fit.statistics.covarianceAvailable = true;
      for (std::size_t i = 0; i < parameters; ++i) {
        const double se = std::sqrt(std::max(0.0, matrix[i * parameters + i]) * variance);
        if (i < 4)
          fit.sigmoidStandardErrors[i] = se;
        else
          fit.shiftStandardErrors[i - 4] = se;
      }
    }
  }
  // A parameter at a limit makes the standard errors describe the search box, not the data.
  fit.runaways = masterCurveRunaways(fit.curve, temperatures, tRef - temperatures.front() + 1.0);
  if (!fit.runaways.empty()) fit.statistics.covarianceAvailable = false;
  if (!fit.statistics.covarianceAvailable) {
    for (double& se : fit.sigmoidStandardErrors) se = NAN;
    for (double& se : fit.shiftStandardErrors) se = NAN;
  }
  return fit;
}

}  // namespace hmadem::rheology
