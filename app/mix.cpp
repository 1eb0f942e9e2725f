// `hmadem mix FILE.toml [--json]`: the mix report — gradation and sieve bands with their masses,
// Bailey ratios, volumetrics (eq. 4-1 of the founding document), and particle counts for a
// 150 mm × 115 mm specimen at each cut-off the founding document studied (ch. 4).

#include <fmt/core.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "hmadem/core/types.hpp"
#include "hmadem/mix/bailey.hpp"
#include "hmadem/mix/mix_file.hpp"
#include "hmadem/mix/particle_sizes.hpp"
#include "hmadem/mix/specimen.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::app {

namespace {

using nlohmann::json;
using namespace hmadem::mix;

// Cut-offs of the founding document's cut-off study (ch. 4) and its standard specimen.
const std::vector<double> kStudyCutoffs_mm{9.5, 4.75, 2.36, 1.18};
constexpr double kStudyDiameter_m = 0.150;
constexpr double kStudyHeight_m = 0.115;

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

json volumetricsJson(const Volumetrics& v) {
  return {{"coarse_aggregate_pct", v.coarse_pct},
          {"fine_aggregate_pct", v.fine_pct},
          {"effective_binder_pct", v.binder_pct},
          {"air_voids_pct", v.airVoids_pct},
          {"gmm_pct", v.gmm_pct},
          {"vma_pct", v.vma_pct},
          {"vfa_pct", v.vfa_pct}};
}

// Volumetrics of a specimen from the volume of its particles (eq. 4-1).
Volumetrics specimenVolumetrics(const MixDesign& d, const SpecimenParticles& p, double volume) {
  double particles = 0.0;
  for (double di : p.diameters_m) particles += kPi / 6.0 * di * di * di;
  return volumetricsFromCoarseFraction(d, particles / volume);
}

json buildReport(const Mix& mix, const std::string& file) {
  const MixDesign& d = mix.design;
  const SpecificGravities g = specificGravities(d);
  json report;
  report["file"] = file;
  report["name"] = mix.name;
  report["design"] = {{"binder_content_pct", d.binderContent_pct},
                      {"gsb", d.gsb},
                      {"gb", d.gb},
                      {"gmm", g.gmm},
                      {"gmm_computed", g.gmmComputed},
                      {"gse", g.gse},
                      {"absorbed_binder_pct", g.absorbedBinder_pct},
                      {"effective_binder_pct", g.effectiveBinder_pct},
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
  const VolumeRatios r = volumeRatios(d);
  report["volume_ratios"] = {{"fine_to_coarse", r.fineToCoarse},
                             {"binder_to_coarse", r.binderToCoarse}};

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
          volumetricsJson(specimenVolumetrics(d, p, crossSectionArea_m2(s) * *s.height_m));
    }
    report["specimen"] = spec;
  }

  // The cut-off study: the same mix in a 150 mm × 115 mm specimen at the target air voids.
  SpecimenTarget study;
  study.diameter_m = kStudyDiameter_m;
  study.height_m = kStudyHeight_m;
  study.airVoids_pct = mix.specimen && mix.specimen->height_m ? mix.specimen->airVoids_pct : 4.0;
  json cutoffs = json::array();
  for (double cutoff : kStudyCutoffs_mm) {
    if (!d.gradation.covers(cutoff) || cutoff >= d.gradation.maximumSize_mm()) continue;
    MixDesign at = d;
    at.cutoff_mm = cutoff;
    const SpecimenParticles p = specimenParticles(at, study);
    const VolumeRatios ratios = volumeRatios(at);
    const Volumetrics v = specimenVolumetrics(at, p, crossSectionArea_m2(study) * kStudyHeight_m);
    cutoffs.push_back({{"cutoff_mm", cutoff},
                       {"particles", p.diameters_m.size()},
                       {"coarse_mass_g", 1e3 * p.coarseMass_kg},
                       {"fine_to_coarse", ratios.fineToCoarse},
                       {"binder_to_coarse", ratios.binderToCoarse},
                       {"coarse_aggregate_pct", v.coarse_pct},
                       {"air_voids_pct", v.airVoids_pct}});
  }
  report["cutoff_study"] = {{"diameter_mm", 1e3 * kStudyDiameter_m},
                            {"height_mm", 1e3 * kStudyHeight_m},
                            {"air_voids_pct", study.airVoids_pct},
                            {"mix_mass_g", 1e3 * specimenMixMass_kg(d, study)},
                            {"cutoffs", cutoffs}};
  return report;
}

std::string ratio(const json& v) {
  return v.is_null() ? "n/a" : fmt::format("{:.3f}", v.get<double>());
}

void printReport(const json& r) {
  const json& d = r["design"];
  fmt::print("Mix: {}\nFile: {}\n\n", r["name"].get<std::string>(), r["file"].get<std::string>());
  fmt::print("Binder content {:.2f} % of mix; G_sb {:.3f}; G_b {:.3f}\n",
             d["binder_content_pct"].get<double>(), d["gsb"].get<double>(), d["gb"].get<double>());
  fmt::print(
      "G_mm {:.4f} ({}); G_se {:.4f}; absorbed binder {:.2f} % of aggregate; effective "
      "binder {:.2f} % of mix\n",
      d["gmm"].get<double>(),
      d["gmm_computed"].get<bool>() ? "computed, assuming no binder absorption: G_se = G_sb"
                                    : "given",
      d["gse"].get<double>(), d["absorbed_binder_pct"].get<double>(),
      d["effective_binder_pct"].get<double>());
  fmt::print("Maximum size {} mm; cut-off {} mm; particle density {:.0f} kg/m3\n\n",
             d["maximum_size_mm"].get<double>(), d["cutoff_mm"].get<double>(),
             d["particle_density_kg_m3"].get<double>());
  fmt::print("{:>10}  {:>10}\n", "sieve_mm", "passing_%");
  for (const json& row : r["gradation"])
    fmt::print("{:>10}  {:>10.1f}\n", row["sieve_mm"].get<double>(),
               row["passing_pct"].get<double>());
  const json& b = r["bailey"];
  fmt::print("\nBailey: NMPS {} mm, half sieve {} mm, PCS {} mm, SCS {} mm, TCS {} mm\n",
             b["nmps_mm"].get<double>(), b["half_sieve_mm"].get<double>(),
             b["pcs_mm"].get<double>(), b["scs_mm"].get<double>(), b["tcs_mm"].get<double>());
  fmt::print("        CA {}   FAc {}   FAf {}\n", ratio(b["ca_ratio"]), ratio(b["fac_ratio"]),
             ratio(b["faf_ratio"]));
  fmt::print("Volume ratios to coarse aggregate (eq. 4-1): fine {:.4f}, effective binder {:.4f}\n",
             r["volume_ratios"]["fine_to_coarse"].get<double>(),
             r["volume_ratios"]["binder_to_coarse"].get<double>());
  if (r.contains("specimen")) {
    const json& s = r["specimen"];
    fmt::print(
        "\nSpecimen: mix {:.1f} g, aggregate {:.1f} g, above the cut-off {:.1f} g, {} "
        "particles\n",
        s["mix_mass_g"].get<double>(), s["aggregate_mass_g"].get<double>(),
        s["coarse_mass_g"].get<double>(), s["particles"].get<std::size_t>());
    fmt::print("{:>9} {:>9} {:>11} {:>10} {:>10} {:>16}\n", "upper_mm", "lower_mm", "retained_%",
               "mass_g", "particles", "particle_mass_g");
    for (const json& band : s["bands"])
      fmt::print("{:>9} {:>9} {:>11.2f} {:>10.1f} {:>10} {:>16.1f}\n",
                 band["upper_mm"].get<double>(), band["lower_mm"].get<double>(),
                 band["retained_pct"].get<double>(), band["mass_g"].get<double>(),
                 band["particles"].get<std::size_t>(), band["particle_mass_g"].get<double>());
    if (s.contains("volumetrics")) {
      const json& v = s["volumetrics"];
      fmt::print(
          "At {} mm: CA {:.2f} %, FA {:.2f} %, binder {:.2f} %, air voids {:.2f} %, "
          "%Gmm {:.2f}, VMA {:.2f} %, VFA {:.2f} %\n",
          s["height_mm"].get<double>(), v["coarse_aggregate_pct"].get<double>(),
          v["fine_aggregate_pct"].get<double>(), v["effective_binder_pct"].get<double>(),
          v["air_voids_pct"].get<double>(), v["gmm_pct"].get<double>(), v["vma_pct"].get<double>(),
          v["vfa_pct"].get<double>());
    }
  }
  const json& c = r["cutoff_study"];
  fmt::print("\nCut-off study: {} mm x {} mm specimen at {} % air voids, mix {:.1f} g\n",
             c["diameter_mm"].get<double>(), c["height_mm"].get<double>(),
             c["air_voids_pct"].get<double>(), c["mix_mass_g"].get<double>());
  fmt::print("{:>10} {:>10} {:>14} {:>9} {:>11} {:>8} {:>7}\n", "cutoff_mm", "particles",
             "coarse_mass_g", "FA/CA", "binder/CA", "V_CA_%", "V_v_%");
  for (const json& row : c["cutoffs"])
    fmt::print("{:>10} {:>10} {:>14.1f} {:>9.4f} {:>11.4f} {:>8.2f} {:>7.2f}\n",
               row["cutoff_mm"].get<double>(), row["particles"].get<std::size_t>(),
               row["coarse_mass_g"].get<double>(), row["fine_to_coarse"].get<double>(),
               row["binder_to_coarse"].get<double>(), row["coarse_aggregate_pct"].get<double>(),
               row["air_voids_pct"].get<double>());
}

}  // namespace

void addMixCommand(CLI::App& root, CommandRunner& runner) {
  auto* cmd = root.add_subcommand(
      "mix",
      "Report a mix design: sieve bands and masses, Bailey ratios, volumetrics (eq. 4-1) "
      "and particle counts at each cut-off");
  auto file = std::make_shared<std::string>();
  auto asJson = std::make_shared<bool>(false);
  cmd->add_option("FILE", *file, "mix file (TOML, docs/formats/mix.md)")->required();
  cmd->add_flag("--json", *asJson, "print the report as JSON");
  cmd->callback([&runner, file, asJson] {
    runner = [file, asJson]() -> ExitCode {
      const json report = buildReport(readMixFile(*file), *file);
      if (*asJson)
        fmt::print("{}\n", report.dump(2));
      else
        printReport(report);
      return 0;
    };
  });
}

}  // namespace hmadem::app
