#include "hmadem/rheology/burgers_fit.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "hmadem/core/error.hpp"
#include "hmadem/rheology/fit_runaway.hpp"

namespace hmadem::rheology {
namespace {

// Each ln p is searched within ± this of its start (a factor e^30 ≈ 1e13 either way).
constexpr double kLogSpan = 30.0;

BurgersParameters fromLog(const double* x) {
  return {std::exp(x[0]), std::exp(x[1]), std::exp(x[2]), std::exp(x[3])};
}

struct ModulusResidual {
  double omega, log10Target;
  bool operator()(const double* x, double* r) const {
    r[0] = log10Target - std::log10(dynamicModulus(fromLog(x), omega));
    return true;
  }
};

struct PhaseResidual {
  double omega, target_rad;
  bool operator()(const double* x, double* r) const {
    r[0] = target_rad - phaseAngle(fromLog(x), omega);
    return true;
  }
};

void buildProblem(ceres::Problem& problem, const BurgersFitTarget& target, double* x) {
  for (std::size_t i = 0; i < target.frequency_Hz.size(); ++i) {
    problem.AddResidualBlock(
        new ceres::NumericDiffCostFunction<ModulusResidual, ceres::CENTRAL, 1, 4>(
            new ModulusResidual{angularFrequency(target.frequency_Hz[i]),
                                target.log10Modulus_MPa[i]}),
        nullptr, x);
  }
  for (std::size_t i = 0; i < target.phaseFrequency_Hz.size(); ++i) {
    problem.AddResidualBlock(
        new ceres::NumericDiffCostFunction<PhaseResidual, ceres::CENTRAL, 1, 4>(new PhaseResidual{
            angularFrequency(target.phaseFrequency_Hz[i]), target.phaseAngle_rad[i]}),
        nullptr, x);
  }
}

}  // namespace

BurgersFit fitBurgers(const BurgersFitTarget& target) {
  const std::size_t n = target.frequency_Hz.size() + target.phaseFrequency_Hz.size();
  if (n < 5 || target.frequency_Hz.empty()) {
    throw InputError({"", "--frequency-window-Hz", std::nullopt, "at least 5 points to fit"},
                     "too few points for the 4 Burgers parameters");
  }
  const auto [minIt, maxIt] =
      std::minmax_element(target.log10Modulus_MPa.begin(), target.log10Modulus_MPa.end());
  const double eLow = std::pow(10.0, *minIt), eHigh = std::pow(10.0, *maxIt);
  const auto [fLo, fHi] =
      std::minmax_element(target.frequency_Hz.begin(), target.frequency_Hz.end());
  const double wLo = angularFrequency(*fLo), wHi = angularFrequency(*fHi);
  const double wMid = std::sqrt(wLo * wHi);

  // Starts: Maxwell spring near the highest modulus, the series plateau near the lowest, and the
  // retardation (η2/E2) and relaxation (η1/E1) times spread over the window.
  double best[4] = {0, 0, 0, 0}, bestStart[4] = {0, 0, 0, 0};
  double bestCost = INFINITY;
  int bestIterations = 0;
  for (double e1Scale : {1.2, 3.0}) {
    const double e1 = e1Scale * eHigh;
    const double e2 = eLow < 0.95 * e1 ? 1.0 / (1.0 / eLow - 1.0 / e1) : e1;
    for (double tau2 : {1.0 / wLo, 1.0 / wMid, 1.0 / wHi}) {
      for (double tau1 : {100.0 / wLo, 10.0 / wLo, 1.0 / wMid}) {
        double x[4] = {std::log(e1), std::log(e1 * tau1), std::log(e2), std::log(e2 * tau2)};
        const double start[4] = {x[0], x[1], x[2], x[3]};
        ceres::Problem problem;
        buildProblem(problem, target, x);
        // Keep the logs finite: a curve that does not show an element pushes it towards 0 or ∞.
        for (int k = 0; k < 4; ++k) {
          problem.SetParameterLowerBound(x, k, x[k] - kLogSpan);
          problem.SetParameterUpperBound(x, k, x[k] + kLogSpan);
        }
        ceres::Solver::Options options;
        options.linear_solver_type = ceres::DENSE_QR;
        options.logging_type = ceres::SILENT;
        options.max_num_iterations = 500;
        options.function_tolerance = 1e-15;
        options.parameter_tolerance = 1e-13;
        options.gradient_tolerance = 1e-16;
        ceres::Solver::Summary summary;
        ceres::Solve(options, &problem, &summary);
        if (summary.IsSolutionUsable() && summary.final_cost < bestCost) {
          bestCost = summary.final_cost;
          std::copy(x, x + 4, best);
          std::copy(start, start + 4, bestStart);
          bestIterations = static_cast<int>(summary.iterations.size());
        }
      }
    }
  }

  BurgersFit fit;
  fit.parameters = fromLog(best);
  fit.statistics.points = n;
  fit.statistics.parameters = 4;
  fit.statistics.solverIterations = bestIterations;
  const double variance = 2.0 * bestCost / static_cast<double>(n - 4);
  fit.statistics.residualStdDev = std::sqrt(variance);
  for (double f : target.frequency_Hz) {
    fit.fittedLog10Modulus_MPa.push_back(
        std::log10(dynamicModulus(fit.parameters, angularFrequency(f))));
  }
  for (double f : target.phaseFrequency_Hz) {
    fit.fittedPhaseAngle_rad.push_back(phaseAngle(fit.parameters, angularFrequency(f)));
  }
  fit.statistics.rSquared = rSquared(target.log10Modulus_MPa, fit.fittedLog10Modulus_MPa);

  ceres::Problem problem;
  double at[4] = {best[0], best[1], best[2], best[3]};
  buildProblem(problem, target, at);
  ceres::Covariance::Options covOptions;
  covOptions.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(covOptions);
  const double values[4] = {fit.parameters.maxwellStiffness, fit.parameters.maxwellViscosity,
                            fit.parameters.kelvinStiffness, fit.parameters.kelvinViscosity};
  double matrix[16];
  const std::vector<const double*> blocks = {at};
  if (covariance.Compute(blocks, &problem) && covariance.GetCovarianceMatrix(blocks, matrix)) {
    fit.statistics.covarianceAvailable = true;
    for (int k = 0; k < 4; ++k) {
      fit.standardErrors[k] = values[k] * std::sqrt(std::max(0.0, matrix[5 * k]) * variance);
    }
  }
  fit.runaways = burgersRunaways(best, bestStart, kLogSpan, *fLo, *fHi);
  if (!fit.runaways.empty()) fit.statistics.covarianceAvailable = false;
  if (!fit.statistics.covarianceAvailable) {
    for (double& se : fit.standardErrors) se = NAN;
  }
  return fit;
}

BurgersFitTarget sampleMasterCurve(const MasterCurve& curve, double temperature_C, double low_Hz,
                                   double high_Hz, int perDecade) {
  BurgersFitTarget target;
  const double a = std::log10(low_Hz), b = std::log10(high_Hz);
  const int steps = std::max(4, static_cast<int>(std::ceil((b - a) * perDecade)));
  for (int i = 0; i <= steps; ++i) {
    const double f = std::pow(10.0, a + (b - a) * i / steps);
    target.frequency_Hz.push_back(f);
    target.log10Modulus_MPa.push_back(curve.log10Modulus_MPa(f, temperature_C));
  }
  return target;
}

BurgersFitTarget burgersTarget(const MasterCurve& curve, const DynamicModulusData& data,
                               double temperature_C, double low_Hz, double high_Hz, int perDecade) {
  BurgersFitTarget target = sampleMasterCurve(curve, temperature_C, low_Hz, high_Hz, perDecade);
  const double shiftAtTarget = curve.shift.log10At(temperature_C);
  for (const auto& p : data.points) {
    if (!p.phaseAngle_deg) continue;
    const double f =
        p.frequency_Hz * std::pow(10.0, curve.shift.log10At(p.temperature_C) - shiftAtTarget);
    // A relative margin of 1e-9 keeps the window's own end points.
    if (f < low_Hz * (1.0 - 1e-9) || f > high_Hz * (1.0 + 1e-9)) continue;
    target.phaseFrequency_Hz.push_back(f);
    target.phaseAngle_rad.push_back(*p.phaseAngle_deg * M_PI / 180.0);
  }
  return target;
}

}  // namespace hmadem::rheology
