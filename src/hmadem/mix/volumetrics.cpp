#include "hmadem/mix/volumetrics.hpp"

#include <string>

#include "hmadem/core/error.hpp"

namespace hmadem::mix {

SpecificGravities specificGravities(const MixDesign& mix) {
  const double pb = mix.binderContent_pct;
  const double ps = 100.0 - pb;
  SpecificGravities g;
  if (mix.gse) {
    // G_se as a mix design report gives it: G_mm follows (AI MS-2) unless given too.
    g.gse = *mix.gse;
    g.gmm = mix.gmm.value_or(100.0 / (ps / g.gse + pb / mix.gb));
    g.gmmComputed = !mix.gmm;
    if (!(g.gse >= mix.gsb * (1.0 - 1e-9)))
      throw InputError(
          InputErrorContext{"", "gse", std::nullopt, ">= G_sb " + std::to_string(mix.gsb)},
          "G_se below G_sb (negative absorption)");
  } else if (!mix.gmm) {
    g.gse = mix.gsb;
    g.gmm = 100.0 / (ps / g.gse + pb / mix.gb);
    g.gmmComputed = true;
  } else {
    g.gmm = *mix.gmm;
    g.gse = ps / (100.0 / g.gmm - pb / mix.gb);
    const double noAbsorption = 100.0 / (ps / mix.gsb + pb / mix.gb);
    if (!(g.gse >= mix.gsb * (1.0 - 1e-9)) || 100.0 / g.gmm <= pb / mix.gb)
      throw InputError(InputErrorContext{"", "gmm", std::nullopt,
                                         ">= " + std::to_string(noAbsorption) +
                                             " (G_se >= G_sb) for this G_sb, G_b and binder"},
                       "G_mm implies an effective aggregate specific gravity below G_sb");
  }
  g.absorbedBinder_pct = 100.0 * mix.gb * (g.gse - mix.gsb) / (mix.gsb * g.gse);
  g.effectiveBinder_pct = pb - g.absorbedBinder_pct * ps / 100.0;
  return g;
}

VolumeRatios volumeRatios(const MixDesign& mix) {
  const double pCut = mix.gradation.percentPassing(mix.cutoff_mm);
  const double ps = 100.0 - mix.binderContent_pct;
  const SpecificGravities g = specificGravities(mix);
  VolumeRatios r;
  r.fine_to_coarse = pCut / (100.0 - pCut);
  r.binder_to_coarse = (g.effectiveBinder_pct / mix.gb) / (ps * (1.0 - pCut / 100.0) / mix.gsb);
  return r;
}

double airVoidsFraction(double coarseFraction, const VolumeRatios& ratios) {
  return 1.0 - coarseFraction * (1.0 + ratios.fine_to_coarse + ratios.binder_to_coarse);
}

double coarseFractionAt(double airVoidsFraction, const VolumeRatios& ratios) {
  return (1.0 - airVoidsFraction) / (1.0 + ratios.fine_to_coarse + ratios.binder_to_coarse);
}

Volumetrics volumetricsFromCoarseFraction(const MixDesign& mix, double coarseFraction) {
  const VolumeRatios r = volumeRatios(mix);
  Volumetrics v;
  v.coarse_pct = 100.0 * coarseFraction;
  v.fine_pct = v.coarse_pct * r.fine_to_coarse;
  v.binder_pct = v.coarse_pct * r.binder_to_coarse;
  // Eq. 4-1 summed from the parts this report gives (V_v = 1 − V_CA − V_FA − V_be), which is
  // airVoidsFraction to the last digit or two; summed so, the parts add up to 100 as printed.
  v.airVoids_pct = 100.0 - v.coarse_pct - v.fine_pct - v.binder_pct;
  v.gmm_pct = 100.0 - v.airVoids_pct;
  v.vma_pct = 100.0 - v.coarse_pct - v.fine_pct;
  v.vfa_pct = v.vma_pct > 0.0 ? 100.0 * v.binder_pct / v.vma_pct : 0.0;
  return v;
}

double airVoidsPct(double coarseAggregateVolume, double specimenVolume,
                   const VolumeRatios& ratios) {
  if (specimenVolume <= 0.0) return 100.0;
  return 100.0 * airVoidsFraction(coarseAggregateVolume / specimenVolume, ratios);
}

double airVoidsPct(const MixDesign& mix, double coarseAggregateVolume, double specimenVolume) {
  return volumetricsFromCoarseFraction(mix, coarseAggregateVolume / specimenVolume).airVoids_pct;
}

}  // namespace hmadem::mix
