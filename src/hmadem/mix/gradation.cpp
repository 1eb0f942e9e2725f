#include "hmadem/mix/gradation.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

#include "hmadem/core/error.hpp"

namespace hmadem::mix {

namespace {
// Relative tolerance for "the same sieve" (cut-offs and control sieves named by their opening).
constexpr double kSameSieve = 1e-9;
}  // namespace

double nearestStandardSieve_mm(double size_mm) {
  double best = standardSieves_mm().front();
  for (double sieve : standardSieves_mm())
    if (std::abs(std::log(sieve / size_mm)) < std::abs(std::log(best / size_mm))) best = sieve;
  return best;
}

std::optional<GradationProblem> checkGradation(const std::vector<double>& sieves_mm,
                                               const std::vector<double>& passing_pct) {
  if (sieves_mm.size() < 2)
    return GradationProblem{0, "sieves_mm", "a gradation needs at least two sieves", ">= 2 sieves"};
  if (passing_pct.size() != sieves_mm.size())
    return GradationProblem{0, "passing_pct",
                            "has " + std::to_string(passing_pct.size()) + " values for " +
                                std::to_string(sieves_mm.size()) + " sieves",
                            "one value per sieve"};
  for (std::size_t i = 0; i < sieves_mm.size(); ++i) {
    if (!std::isfinite(sieves_mm[i]) || sieves_mm[i] <= 0.0)
      return GradationProblem{i, "sieves_mm", "sieve opening must be positive", "> 0 mm"};
    if (i > 0 && !(sieves_mm[i] < sieves_mm[i - 1]))
      return GradationProblem{i, "sieves_mm", "sieves must be listed from the largest down",
                              fmt::format("< {:g} mm", sieves_mm[i - 1])};
    if (!std::isfinite(passing_pct[i]) || passing_pct[i] < 0.0 || passing_pct[i] > 100.0)
      return GradationProblem{i, "passing_pct", "percent passing out of range", "0 to 100"};
    if (i > 0 && passing_pct[i] > passing_pct[i - 1])
      return GradationProblem{i, "passing_pct",
                              "percent passing increases as the sieves get smaller",
                              fmt::format("<= {:g} (the sieve above)", passing_pct[i - 1])};
  }
  if (passing_pct.front() != 100.0)
    return GradationProblem{
        0, "passing_pct", "the largest sieve must pass all the aggregate",
        fmt::format("100, or at least {:g} with a larger standard sieve to add (then added at 100)",
                    kNearlyAllPassing_pct)};
  return std::nullopt;
}

std::optional<std::string> completeLargestSieve(std::vector<double>& sieves_mm,
                                                std::vector<double>& passing_pct) {
  if (sieves_mm.empty() || passing_pct.empty()) return std::nullopt;
  const double largest = sieves_mm.front(), passing = passing_pct.front();
  if (!(passing < 100.0 && passing >= kNearlyAllPassing_pct)) return std::nullopt;
  // The smallest standard sieve coarser than the largest one listed.
  double next = 0.0;
  for (double sieve : standardSieves_mm())
    if (sieve > largest * (1.0 + kSameSieve)) next = sieve;
  if (next == 0.0) return std::nullopt;
  sieves_mm.insert(sieves_mm.begin(), next);
  passing_pct.insert(passing_pct.begin(), 100.0);
  return fmt::format(
      "the largest sieve, {:g} mm, passes {:g} % (not all the aggregate): the next larger "
      "standard sieve, {:g} mm, is taken to pass 100 %, so the maximum size is {:g} mm",
      largest, passing, next, next);
}

Gradation::Gradation(std::vector<double> sieves_mm, std::vector<double> passing_pct)
    : sieves_(std::move(sieves_mm)), passing_(std::move(passing_pct)) {
  if (const auto bad = checkGradation(sieves_, passing_))
    throw InputError(
        InputErrorContext{"", "gradation." + bad->key + "[" + std::to_string(bad->index) + "]",
                          std::nullopt, bad->expected},
        bad->problem);
}

double Gradation::maximumSize_mm() const {
  std::size_t i = 0;
  while (i + 1 < sieves_.size() && passing_[i + 1] >= 100.0) ++i;
  return sieves_[i];
}

bool Gradation::covers(double size_mm) const {
  return !sieves_.empty() && size_mm >= sieves_.back() * (1.0 - kSameSieve);
}

double Gradation::percentPassing(double size_mm) const {
  if (!covers(size_mm))
    throw std::domain_error("percent passing asked below the smallest sieve of the gradation");
  if (size_mm >= sieves_.front()) return 100.0;
  for (std::size_t i = 1; i < sieves_.size(); ++i) {
    if (size_mm >= sieves_[i] * (1.0 - kSameSieve)) {
      if (std::abs(size_mm - sieves_[i]) <= kSameSieve * sieves_[i]) return passing_[i];
      const double t = std::log(size_mm / sieves_[i]) / std::log(sieves_[i - 1] / sieves_[i]);
      return passing_[i] + t * (passing_[i - 1] - passing_[i]);
    }
  }
  return passing_.back();
}

}  // namespace hmadem::mix
