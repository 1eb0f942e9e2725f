#include "hmadem/specimen/film_setup.hpp"

#include <fmt/core.h>

#include "hmadem/core/units.hpp"
#include "hmadem/mix/film_thickness.hpp"

namespace hmadem::specimen {

using io::Range;

std::optional<double> FilmDefaults::shell_um(double fraction) const {
  const double shell = mix::masticShellThickness_m(radii_m, fraction * masticToCoarse) / units::um;
  if (!(shell > 0.0)) return std::nullopt;
  return shell;
}

bool filmRequested(io::ScenarioReader& reader) {
  if (!reader.has("contact.film")) return false;
  return reader.boolean("contact.film.enabled", true);
}

CoatedStoneLaws readCoatedStoneLaws(io::ScenarioReader& reader, const BurgersLawParameters& mastic,
                                    const BurgersLawParameters& wallMastic,
                                    const FilmDefaults& defaults) {
  FilmReport report;
  report.enabled = true;
  // The film's thickness: given, or from the mix by one of the two standard estimates
  // (docs/validation/sgc.md, "The mastic film", says why the binder film is the default).
  const std::string from =
      reader.choice("contact.film.thickness_from", {"binder-film", "mastic-shell"}, "binder-film");
  const bool shell = from == "mastic-shell";
  if (reader.has("contact.film.shell_fraction") && !shell) {
    throw InputError(reader.context("contact.film.shell_fraction",
                                    "only with thickness_from = \"mastic-shell\""),
                     "a fraction of the mastic shell for a film that is not a mastic shell");
  }
  const double fraction =
      shell ? reader.number("contact.film.shell_fraction", Range::openClosed(0.0, 1.0), 1.0) : 1.0;
  report.shellFraction = fraction;
  const std::optional<double> computed =
      shell ? defaults.shell_um(fraction) : defaults.binderFilm_um;
  if (reader.has("contact.film.thickness_um")) {
    report.thickness_um = reader.number("contact.film.thickness_um", Range::positive());
    report.thicknessSource = "scenario";
  } else if (computed) {
    report.thickness_um = *computed;
    report.thicknessSource =
        shell ? fmt::format(
                    "mix: mastic shell, {}fine aggregate + effective binder over the "
                    "coarse surface",
                    fraction < 1.0 ? fmt::format("{:g} of the ", fraction) : "")
              : "mix: binder film thickness, surface-area method";
  } else {
    throw InputError(reader.context("contact.film.thickness_um", "> 0 µm"),
                     fmt::format("the film needs a thickness: give thickness_um, or a [mix] file "
                                 "{}to compute it from ({})",
                                 shell ? "" : "with sieves down to 0.075 mm ", from));
  }
  // The residual: with a mastic shell, the binder film stays between the stones; a binder film
  // itself is squeezed out to the stones' contact.
  const double residualDefault = shell ? defaults.binderFilm_um.value_or(0.0) : 0.0;
  if (!reader.has("contact.film.residual_um") && !(residualDefault < report.thickness_um)) {
    throw InputError(reader.context("contact.film.thickness_um", "> the residual film"),
                     fmt::format("film {:g} µm is thinner than the mix's binder film {:g} µm: "
                                 "give residual_um as well",
                                 report.thickness_um, residualDefault));
  }
  report.residual_um = reader.number("contact.film.residual_um",
                                     Range::closedOpen(0.0, report.thickness_um), residualDefault);
  report.residualSource = reader.has("contact.film.residual_um") ? "scenario"
                          : shell && defaults.binderFilm_um
                              ? "mix: binder film thickness, surface-area method"
                              : "none: the stones bear once the film is squeezed out";

  report.yieldStress_kPa =
      reader.has("contact.film.yield_stress_kPa")
          ? reader.number("contact.film.yield_stress_kPa", Range::open(0.0, 1e6))
          : 0.0;

  report.slipCompaction =
      reader.number("contact.film.slip_compaction", Range::closed(0.0, 10.0), 0.0);

  if (reader.has("contact.film.slip_compaction_decay") && !(report.slipCompaction > 0.0)) {
    throw InputError(
        reader.context("contact.film.slip_compaction_decay", "only with slip_compaction > 0"),
        "a fall-off of a slip compaction the film does not have");
  }
  report.slipCompactionDecay =
      reader.has("contact.film.slip_compaction_decay")
          ? reader.number("contact.film.slip_compaction_decay", Range::openClosed(0.0, 1.0))
          : 0.0;

  if (reader.has("contact.film.slip_compaction_air_exponent") && !(report.slipCompaction > 0.0)) {
    throw InputError(reader.context("contact.film.slip_compaction_air_exponent",
                                    "only with slip_compaction > 0"),
                     "an outflow into the air voids of a slip compaction the film does not have");
  }
  report.slipCompactionAirExponent =
      reader.has("contact.film.slip_compaction_air_exponent")
          ? reader.number("contact.film.slip_compaction_air_exponent", Range::openClosed(0.0, 10.0))
          : 0.0;

  StoneCoreParameters core;
  core.youngsModulus_GPa = reader.number("contact.core.youngs_modulus_GPa",
                                         Range::closed(1e-3, 1e3), core.youngsModulus_GPa);
  core.poisson = reader.number("contact.core.poisson", Range::open(-1.0, 0.5), core.poisson);
  core.friction_angle_deg = reader.number("contact.core.friction_angle_deg",
                                          Range::closedOpen(0.0, 90.0), core.friction_angle_deg);
  StoneCoreParameters wallCore = core;
  wallCore.friction_angle_deg =
      reader.number("contact.core.wall_friction_angle_deg", Range::closedOpen(0.0, 90.0),
                    wallMastic.friction_angle_deg);
  report.coreModulus_GPa = core.youngsModulus_GPa;
  report.coreFrictionAngle_deg = core.friction_angle_deg;

  const MasticFilmParameters film{
      report.thickness_um * units::um,     report.residual_um * units::um,
      report.yieldStress_kPa * units::kPa, report.slipCompaction,
      report.slipCompactionDecay,          report.slipCompactionAirExponent};
  return {CoatedStoneLaw(mastic, film, core), CoatedStoneLaw(wallMastic, film, wallCore), report};
}

void requireFilmOutflow(io::ScenarioReader& reader, const FilmReport& film,
                        const std::string& whyNot) {
  if (!(film.slipCompactionAirExponent > 0.0) || whyNot.empty()) return;
  throw InputError(reader.context("contact.film.slip_compaction_air_exponent",
                                  "only in an SGC run with [mix] pore_pressure = true"),
                   whyNot);
}

nlohmann::json filmJson(const FilmReport& film) {
  if (!film.enabled) return {{"enabled", false}};
  return {{"enabled", true},
          {"thickness_um", film.thickness_um},
          {"thickness_source", film.thicknessSource},
          {"shell_fraction", film.shellFraction},
          {"residual_um", film.residual_um},
          {"residual_source", film.residualSource},
          {"yield_stress_kPa", film.yieldStress_kPa > 0.0 ? nlohmann::json(film.yieldStress_kPa)
                                                          : nlohmann::json(nullptr)},
          {"slip_compaction", film.slipCompaction},
          {"slip_compaction_decay", film.slipCompactionDecay > 0.0
                                        ? nlohmann::json(film.slipCompactionDecay)
                                        : nlohmann::json(nullptr)},
          {"slip_compaction_air_exponent", film.slipCompactionAirExponent > 0.0
                                               ? nlohmann::json(film.slipCompactionAirExponent)
                                               : nlohmann::json(nullptr)},
          {"core_youngs_modulus_GPa", film.coreModulus_GPa},
          {"core_friction_angle_deg", film.coreFrictionAngle_deg}};
}

std::string filmLogLine(const FilmReport& film) {
  if (!film.enabled)
    return "contact: no mastic film (the Burgers law acts from the spheres' surfaces)";
  return fmt::format(
      "contact: mastic film {:.1f} µm on each stone ({}), residual {:.2f} µm ({}){}{}; stone core "
      "E = {:g} GPa, friction {:.2f}°",
      film.thickness_um, film.thicknessSource, film.residual_um, film.residualSource,
      film.yieldStress_kPa > 0.0 ? fmt::format(", yields at {:g} kPa", film.yieldStress_kPa)
                                 : std::string(),
      film.slipCompaction > 0.0
          ? fmt::format(
                ", compacts by {:g} of the slip{}{}", film.slipCompaction,
                film.slipCompactionDecay > 0.0
                    ? fmt::format(" (falling off as e^(-used/{:g}))", film.slipCompactionDecay)
                    : std::string(),
                film.slipCompactionAirExponent > 0.0
                    ? fmt::format(" times (pore air share)^{:g} under the platen",
                                  film.slipCompactionAirExponent)
                    : std::string())
          : std::string(),
      film.coreModulus_GPa, film.coreFrictionAngle_deg);
}

}  // namespace hmadem::specimen
