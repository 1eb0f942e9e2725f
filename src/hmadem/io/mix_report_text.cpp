#include <fmt/core.h>

#include <string>

#include "hmadem/io/mix_report.hpp"

namespace hmadem::io {
namespace {

using nlohmann::json;

std::string ratio(const json& v) {
  return v.is_null() ? "n/a" : fmt::format("{:.3f}", v.get<double>());
}

// A number of the report, or "n/a" where it is null (not computed).
std::string number(const json& v, const char* format) {
  return v.is_null() ? "n/a" : fmt::format(fmt::runtime(format), v.get<double>());
}

std::string verdict(const json& ok) {
  return ok.is_null() ? "" : ok.get<bool>() ? " ok" : " NOT MET";
}

void printSuperpave(const json& m) {
  fmt::print(
      "AASHTO M 323 (dense-graded mixes; SMA is AASHTO M 325): nominal maximum aggregate size "
      "{} mm (Bailey NMPS {} mm); at the design {} % air voids:\n",
      m["nmas_mm"].get<double>(), m["bailey_nmps_mm"].get<double>(),
      m["design_air_voids_pct"].get<double>());
  fmt::print("  VMA {} % (minimum {} %){}\n", number(m["vma_pct"], "{:.1f}"),
             number(m["vma_min_pct"], "{:.1f}"), verdict(m["vma_ok"]));
  fmt::print("  VFA {} %:", number(m["vfa_pct"], "{:.1f}"));
  for (const json& range : m["vfa_ranges"])
    fmt::print(" {:g}-{:g} % for {}{};", range["min_pct"].get<double>(),
               range["max_pct"].get<double>(), range["traffic"].get<std::string>(),
               verdict(range["ok"]));
  fmt::print("\n  dust proportion P_0.075/P_be {} (range {:g}-{:g}){}\n",
             number(m["dust_proportion"], "{:.2f}"), m["dust_proportion_range"][0].get<double>(),
             m["dust_proportion_range"][1].get<double>(), verdict(m["dust_proportion_ok"]));
  for (const json& what : m["not_computed"])
    fmt::print("  not computed: {}\n", what.get<std::string>());
}

}  // namespace

void printMixReport(const json& r) {
  const json& d = r["design"];
  fmt::print("Mix: {}\nFile: {}\n\n", r["name"].get<std::string>(), r["file"].get<std::string>());
  for (const json& note : r["notes"]) fmt::print("Note: {}\n", note.get<std::string>());
  if (!r["notes"].empty()) fmt::print("\n");
  fmt::print("Binder content {:.2f} % of mix; G_sb {}; G_b {:.3f}\n",
             d["binder_content_pct"].get<double>(),
             d["gsb"].is_null()
                 ? fmt::format("unknown (taken = G_se {:.3f})", d["gsb_assumed"].get<double>())
                 : fmt::format("{:.3f}", d["gsb"].get<double>()),
             d["gb"].get<double>());
  const char* gmmSource = !d["gmm_computed"].get<bool>() ? "given"
                          : d["gse_given"].get<bool>()   ? "computed from the given G_se"
                                                         : "computed, assuming no binder "
                                                           "absorption: G_se = G_sb";
  fmt::print(
      "G_mm {:.4f} ({}); G_se {:.4f}; absorbed binder {} % of aggregate; effective binder {} "
      "% of mix\n",
      d["gmm"].get<double>(), gmmSource, d["gse"].get<double>(),
      number(d["absorbed_binder_pct"], "{:.2f}"), number(d["effective_binder_pct"], "{:.2f}"));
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
  printSuperpave(r["superpave"]);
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
          "%Gmm {:.2f}, VMA {} %, VFA {} %\n",
          s["height_mm"].get<double>(), v["coarse_aggregate_pct"].get<double>(),
          v["fine_aggregate_pct"].get<double>(), v["effective_binder_pct"].get<double>(),
          v["air_voids_pct"].get<double>(), v["gmm_pct"].get<double>(),
          number(v["vma_pct"], "{:.2f}"), number(v["vfa_pct"], "{:.2f}"));
      if (!s["air_voids_note"].get<std::string>().empty())
        fmt::print("Note: {}\n", s["air_voids_note"].get<std::string>());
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

}  // namespace hmadem::io
