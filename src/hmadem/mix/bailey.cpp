#include "hmadem/mix/bailey.hpp"

#include <cmath>

#include "hmadem/core/error.hpp"

namespace hmadem::mix {

namespace {
// Bailey's control-sieve factor 0.22 (from two-dimensional packing of particles of one size:
// the gap between touching discs is about 0.22 of their diameter).
constexpr double kControlFactor = 0.22;

bool sameSieve(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(a, b);
}
}  // namespace

BaileySieves baileySieves(const Gradation& gradation) {
  const auto& sieves = gradation.sieves_mm();
  const auto& passing = gradation.passing_pct();
  // First sieve retaining more than 10 % cumulatively; NMPS is the gradation's sieve above it.
  std::size_t first = sieves.size() - 1;
  for (std::size_t i = 0; i < sieves.size(); ++i)
    if (passing[i] < 90.0) {
      first = i;
      break;
    }
  BaileySieves s;
  s.nmps_mm = sieves[first == 0 ? 0 : first - 1];
  // The half sieve is 0.5·NMPS itself; it is a standard sieve for every NMPS but 12.5 mm (6.25 mm,
  // read by interpolation) once 18.75 is taken as the 19 mm sieve (within 3 %).
  const double half = 0.5 * s.nmps_mm;
  const double halfStandard = nearestStandardSieve_mm(half);
  s.half_mm = std::abs(std::log(halfStandard / half)) < 0.03 ? halfStandard : half;
  s.pcs_mm = nearestStandardSieve_mm(kControlFactor * s.nmps_mm);
  s.scs_mm = nearestStandardSieve_mm(kControlFactor * s.pcs_mm);
  s.tcs_mm = nearestStandardSieve_mm(kControlFactor * s.scs_mm);
  return s;
}

BaileyRatios baileyRatios(const Gradation& gradation) {
  BaileyRatios r;
  r.sieves = baileySieves(gradation);
  const auto p = [&](double size) { return gradation.percentPassing(size); };
  if (!gradation.covers(r.sieves.pcs_mm))
    throw InputError(InputErrorContext{"", "gradation.sieves_mm", std::nullopt,
                                       "sieves down to " + std::to_string(r.sieves.pcs_mm) +
                                           " mm (the Bailey primary control sieve)"},
                     "the gradation stops above its primary control sieve");
  const double half = p(r.sieves.half_mm);
  const double pcs = p(r.sieves.pcs_mm);
  r.ca = half < 100.0 ? (half - pcs) / (100.0 - half) : 0.0;
  if (gradation.covers(r.sieves.scs_mm) && pcs > 0.0) r.faCoarse = p(r.sieves.scs_mm) / pcs;
  if (gradation.covers(r.sieves.tcs_mm) && gradation.covers(r.sieves.scs_mm) &&
      p(r.sieves.scs_mm) > 0.0)
    r.faFine = p(r.sieves.tcs_mm) / p(r.sieves.scs_mm);
  return r;
}

Gradation gradationForCaRatio(const Gradation& gradation, double targetCa) {
  const BaileySieves s = baileySieves(gradation);
  const double half = gradation.percentPassing(s.half_mm);
  const double pcs = gradation.percentPassing(s.pcs_mm);
  const double newPcs = half - targetCa * (100.0 - half);
  const std::string range = "0 to " + std::to_string(half / (100.0 - half)) +
                            " for this gradation (P_PCS between 0 and P_half)";
  if (!std::isfinite(targetCa) || targetCa < 0.0 || newPcs < 0.0 || half >= 100.0 || pcs <= 0.0)
    throw InputError(InputErrorContext{"", "gradation.target_ca_ratio", std::nullopt, range},
                     "CA ratio cannot be reached");
  std::vector<double> sieves = gradation.sieves_mm();
  std::vector<double> passing = gradation.passing_pct();
  // Make sure the half sieve and the PCS are listed, so the new ratio is read at listed sieves.
  for (double control : {s.half_mm, s.pcs_mm}) {
    bool listed = false;
    for (double sieve : sieves) listed = listed || sameSieve(sieve, control);
    if (listed || control > sieves.front()) continue;
    std::size_t at = 0;
    while (at < sieves.size() && sieves[at] > control) ++at;
    passing.insert(passing.begin() + static_cast<long>(at), gradation.percentPassing(control));
    sieves.insert(sieves.begin() + static_cast<long>(at), control);
  }
  for (std::size_t i = 0; i < sieves.size(); ++i) {
    if (sieves[i] <= s.pcs_mm * (1.0 + 1e-9)) {
      passing[i] *= newPcs / pcs;
    } else if (sieves[i] < s.half_mm * (1.0 - 1e-9)) {
      // half == pcs (CA 0): the sieves between both pass P_half and keep it.
      if (half > pcs) passing[i] = half - (half - passing[i]) * (half - newPcs) / (half - pcs);
    }
  }
  return Gradation(std::move(sieves), std::move(passing));
}

}  // namespace hmadem::mix
