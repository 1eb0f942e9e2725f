#include "hmadem/io/mix_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <vector>

#include "hmadem/core/types.hpp"
#include "hmadem/mix/bailey.hpp"
#include "hmadem/mix/cutoff_study.hpp"
#include "hmadem/mix/particle_sizes.hpp"
#include "hmadem/mix/specimen.hpp"
#include "hmadem/mix/superpave_criteria.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::io {
namespace {

using nlohmann::json;
using namespace hmadem::mix;

json optionalNumber(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

json bandsJson(const std::vector<SieveBand>& bands) {
  json out = json::array();
  for (const SieveBand& b : bands)
    out.push_back({{"upper_mm", b.upper_mm},
                   {"lower_mm", b.lower_mm},
                   {"retained_pct", b.fraction_pct},
                   {"mass_g", 1e3 * b.mass_kg},
                   {"particles", b.count},
                   {"particle_mass_g", 1e3 * b.particleMass_kg}});
  return out;
}

// A number that needs G_sb: null where the mix design gave none.
json known(const MixDesign& d, double value) {
  return d.gsbKnown ? json(value) : json(nullptr);
}

json volumetricsJson(const MixDesign& d, const Volumetrics& v) {
  return {{"coarse_aggregate_pct", v.coarse_pct},
          {"fine_aggregate_pct", v.fine_pct},
          {"effective_binder_pct", v.binder_pct},
          {"air_voids_pct", v.airVoids_pct},
          {"gmm_pct", v.gmm_pct},
          {"vma_pct", known(d, v.vma_pct)},
          {"vfa_pct", known(d, v.vfa_pct)}};
}

// AASHTO M 323: nominal maximum aggregate size and the criteria at the design air voids, VMA and
// VFA by eq. 4-1 at V_v = 4 % (the one owner of the volumetrics), dust proportion P_0.075/P_be.
json superpaveJson(const MixDesign& d, const SpecificGravities& g, double baileyNmps_mm) {
  const double nmas = nominalMaximumSize_mm(d.gradation);
  const VolumeRatios r = volumeRatios(d);
  const double coarse = coarseFractionAt(kDesignAirVoids_pct / 100.0, r);
  const Volumetrics v = volumetricsFromCoarseFraction(d, coarse);
  const std::optional<double> vmaMin = minimumVma_pct(nmas);
  json out = {{"nmas_mm", nmas},
              {"bailey_nmps_mm", baileyNmps_mm},
              {"design_air_voids_pct", kDesignAirVoids_pct},
              {"vma_pct", known(d, v.vma_pct)},
              {"vma_min_pct", vmaMin ? json(*vmaMin) : json(nullptr)},
              {"vma_ok", d.gsbKnown && vmaMin ? json(v.vma_pct >= *vmaMin) : json(nullptr)},
              {"vfa_pct", known(d, v.vfa_pct)}};
  json vfa = json::array();
  for (const VfaRange& range : vfaRanges(nmas)) {
    const bool ok = v.vfa_pct >= range.min_pct && v.vfa_pct <= range.max_pct;
    vfa.push_back({{"traffic", range.traffic},
                   {"min_pct", range.min_pct},
                   {"max_pct", range.max_pct},
                   {"ok", d.gsbKnown ? json(ok) : json(nullptr)}});
  }
  out["vfa_ranges"] = vfa;
  const DustRange dust = dustProportionRange(nmas);
  const bool hasDust = d.gradation.covers(0.075);
  const double p0075 = hasDust ? d.gradation.percentPassing(0.075) : 0.0;
  const double proportion = p0075 / g.effectiveBinder_pct;
  const bool dustKnown = hasDust && d.gsbKnown && g.effectiveBinder_pct > 0.0;
  out["passing_0075_pct"] = hasDust ? json(p0075) : json(nullptr);
  out["dust_proportion"] = dustKnown ? json(proportion) : json(nullptr);
  out["dust_proportion_range"] = {dust.min, dust.max};
  out["dust_proportion_ok"] =
      dustKnown ? json(proportion >= dust.min && proportion <= dust.max) : json(nullptr);
  std::vector<std::string> missing;
  if (!d.gsbKnown) missing = {"VMA", "VFA", "dust proportion (needs P_be)"};
  if (!hasDust) missing.push_back("dust proportion (the gradation stops above 0.075 mm)");
  out["not_computed"] = missing;
  return out;
}

// Why the specimen's air voids (eq. 4-1 from its particles) differ from the ones asked for: each
// band holds whole particles, so the particles' volume misses the band's aggregate volume by up to
// half a particle a band. The change in air voids is that volume, with the fine aggregate and
// binder eq. 4-1 adds to it, over the specimen's volume.
std::string airVoidsNote(const MixDesign& d, const SpecimenParticles& p, const SpecimenTarget& s) {
  const double volume = crossSectionArea_m2(s) * *s.height_m;
  const Volumetrics v = specimenVolumetrics(d, p, volume);
  double extraMass = 0.0;
  for (const SieveBand& band : p.bands) extraMass += band.particleMass_kg - band.mass_kg;
  const double extraVolume = extraMass / (d.gsb * kWaterDensity_kg_m3);
  const VolumeRatios r = volumeRatios(d);
  const double rounding =
      -100.0 * extraVolume * (1.0 + r.fine_to_coarse + r.binder_to_coarse) / volume;
  const double difference = v.airVoids_pct - s.airVoids_pct;
  if (std::abs(difference) < 0.005) return "";
  return fmt::format(
      "the specimen's particles give {:.2f} % air voids for the {:.2f} % asked: each sieve band "
      "holds whole particles, {:+.0f} mm3 of aggregate against the gradation's share, which "
      "changes the air voids by {:+.2f} points (eq. 4-1 counts the fine aggregate and binder "
      "that go with them){}",
      v.airVoids_pct, s.airVoids_pct, extraVolume * 1e9, rounding,
      std::abs(rounding - difference) > 0.01
          ? fmt::format("; {:+.2f} points remain unexplained by rounding", difference - rounding)
          : std::string("; a larger specimen or a finer cut-off (smaller particles) rounds "
                        "less relative to its volume"));
}

}  // namespace

json mixReport(const Mix& mix, const std::string& file) {
  const MixDesign& d = mix.design;
  const SpecificGravities g = specificGravities(d);
  json report;
  report["file"] = file;
  report["name"] = mix.name;
  report["notes"] = mix.notes;
  report["design"] = {{"binder_content_pct", d.binderContent_pct},
                      {"gsb", d.gsbKnown ? json(d.gsb) : json(nullptr)},
                      {"gsb_assumed", d.gsbKnown ? json(nullptr) : json(d.gsb)},
                      {"gse_given", d.gse.has_value()},
                      {"gb", d.gb},
                      {"gmm", g.gmm},
                      {"gmm_computed", g.gmmComputed},
                      {"gse", g.gse},
                      {"absorbed_binder_pct", known(d, g.absorbedBinder_pct)},
                      {"effective_binder_pct", known(d, g.effectiveBinder_pct)},
                      {"cutoff_mm", d.cutoff_mm},
                      {"maximum_size_mm", d.gradation.maximumSize_mm()},
                      {"particle_density_kg_m3", d.particleDensity_kg_m3}};
  json gradation = json::array();
  for (std::size_t i = 0; i < d.gradation.sieves_mm().size(); ++i)
    gradation.push_back(
        {{"sieve_mm", d.gradation.sieves_mm()[i]}, {"passing_pct", d.gradation.passing_pct()[i]}});
  report["gradation"] = gradation;
  const BaileyRatios b = baileyRatios(d.gradation);
  report["bailey"] = {{"nmps_mm", b.sieves.nmps_mm},
                      {"half_sieve_mm", b.sieves.half_mm},
                      {"pcs_mm", b.sieves.pcs_mm},
                      {"scs_mm", b.sieves.scs_mm},
                      {"tcs_mm", b.sieves.tcs_mm},
                      {"ca_ratio", b.ca},
                      {"fac_ratio", optionalNumber(b.faCoarse)},
                      {"faf_ratio", optionalNumber(b.faFine)}};
  report["superpave"] = superpaveJson(d, g, b.sieves.nmps_mm);
  const VolumeRatios r = volumeRatios(d);
  report["volume_ratios"] = {{"fine_to_coarse", r.fine_to_coarse},
                             {"binder_to_coarse", r.binder_to_coarse}};

  if (mix.specimen) {
    const SpecimenTarget& s = *mix.specimen;
    const SpecimenParticles p = specimenParticles(d, s);
    json spec = {{"shape", s.shape == SpecimenShape::Cylinder ? "cylinder" : "box"},
                 {"mix_mass_g", 1e3 * p.mixMass_kg},
                 {"aggregate_mass_g", 1e3 * p.aggregateMass_kg},
                 {"coarse_mass_g", 1e3 * p.coarseMass_kg},
                 {"particles", p.diameters_m.size()},
                 {"bands", bandsJson(p.bands)}};
    if (s.shape == SpecimenShape::Cylinder) {
      spec["diameter_mm"] = 1e3 * s.diameter_m;
    } else {
      spec["length_mm"] = 1e3 * s.length_m;
      spec["width_mm"] = 1e3 * s.width_m;
    }
    if (s.height_m) {
      spec["height_mm"] = 1e3 * *s.height_m;
      spec["volumetrics"] =
          volumetricsJson(d, specimenVolumetrics(d, p, crossSectionArea_m2(s) * *s.height_m));
      spec["air_voids_requested_pct"] = s.airVoids_pct;
      spec["air_voids_note"] = airVoidsNote(d, p, s);
    }
    report["specimen"] = spec;
  }

  // The cut-off study: the same mix in a 150 mm × 115 mm specimen at the target air voids.
  const CutoffStudy study =
      cutoffStudy(d, mix.specimen && mix.specimen->height_m ? mix.specimen->airVoids_pct : 4.0);
  json cutoffs = json::array();
  for (const CutoffStudyRow& row : study.rows) {
    cutoffs.push_back({{"cutoff_mm", row.cutoff_mm},
                       {"particles", row.particles},
                       {"coarse_mass_g", 1e3 * row.coarseMass_kg},
                       {"fine_to_coarse", row.ratios.fine_to_coarse},
                       {"binder_to_coarse", row.ratios.binder_to_coarse},
                       {"coarse_aggregate_pct", row.volumetrics.coarse_pct},
                       {"air_voids_pct", row.volumetrics.airVoids_pct}});
  }
  report["cutoff_study"] = {{"diameter_mm", 1e3 * study.specimen.diameter_m},
                            {"height_mm", 1e3 * *study.specimen.height_m},
                            {"air_voids_pct", study.specimen.airVoids_pct},
                            {"mix_mass_g", 1e3 * study.mixMass_kg},
                            {"cutoffs", cutoffs}};
  return report;
}

}  // namespace hmadem::io
