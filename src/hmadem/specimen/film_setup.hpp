#pragma once
// [contact.film] and [contact.core]: the mastic film around each stone and the stone-on-stone
// contact of CoatedStoneLaw (contact/coated_stone_law.hpp), with the defaults taken from the mix.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "hmadem/contact/coated_stone_law.hpp"
#include "hmadem/io/scenario_reader.hpp"

namespace hmadem::specimen {

// What the mix says about the film, before the scenario's keys: the mastic shell of the specimen's
// particles and the mix's binder film (mix/film_thickness.hpp); unset without a mix.
// `[contact.film] thickness_from` picks one ("binder-film", the default, or "mastic-shell"); with a
// mastic shell, `shell_fraction` says how much of the mastic coats the stones.
struct FilmDefaults {
  std::vector<double> radii_m;          // the specimen's particles, for the shell equation
  double masticToCoarse = 0.0;          // V_mastic / V_CA of eq. 4-1; 0 without a mix
  std::optional<double> binderFilm_um;  // T_F by the surface-area method

  // The shell that holds `fraction` of the mastic (mix/film_thickness.hpp); unset without a mix.
  std::optional<double> shell_um(double fraction = 1.0) const;
};

// The film as the run uses it, for log.txt and summary.json.
struct FilmReport {
  bool enabled = false;
  double thickness_um = 0.0, residual_um = 0.0;
  double shellFraction = 1.0;  // of the mastic held as the shell (1 unless a mastic shell says so)
  double yieldStress_kPa = 0.0;                 // σ_y of the film; 0: it does not yield
  double slipCompaction = 0.0;                  // β of the film; 0: slip does not compact it
  double slipCompactionDecay = 0.0;             // θ0 of its fall-off; 0: none
  double slipCompactionAirExponent = 0.0;       // m of its outflow into the air voids; 0: none
  std::string thicknessSource, residualSource;  // "scenario" or how the mix gave it
  double coreModulus_GPa = 0.0, coreFrictionAngle_deg = 0.0;
};

// Whether the scenario asks for the film: a [contact.film] table with `enabled` not false.
bool filmRequested(io::ScenarioReader& reader);

// The particle and wall laws with the film, for the Burgers mastic `mastic` (particles) and
// `wallMastic` (walls, its own friction). Throws InputError naming the key when the film has no
// thickness (no mix and no `thickness_um`) or a value is out of range.
struct CoatedStoneLaws {
  CoatedStoneLaw particle, wall;
  FilmReport report;
};
CoatedStoneLaws readCoatedStoneLaws(io::ScenarioReader& reader, const BurgersLawParameters& mastic,
                                    const BurgersLawParameters& wallMastic,
                                    const FilmDefaults& defaults);

// A film with `slip_compaction_air_exponent` needs a compactor that hands it the pores' air share
// (control::FilmOutflow: the SGC with the mastic's pores). Throws InputError naming the key, with
// `whyNot` as the reason, when the film has one and `whyNot` is not empty.
void requireFilmOutflow(io::ScenarioReader& reader, const FilmReport& film,
                        const std::string& whyNot);

nlohmann::json filmJson(const FilmReport& film);
std::string filmLogLine(const FilmReport& film);

}  // namespace hmadem::specimen
