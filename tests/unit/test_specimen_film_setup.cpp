// [contact.film] from the mix (issue 13): the mastic shell holds the mix's mastic, or the
// fraction `shell_fraction` of it, by the shell equation Σ(4π/3)[(R + t)³ − R³] = f·m·ΣR³; the
// key is refused (exit 2, InputError naming it) out of (0, 1] or without a mastic shell.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hmadem/core/error.hpp"
#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/specimen/film_setup.hpp"

namespace hmadem::specimen {
namespace {

FilmDefaults twoSizes() {
  FilmDefaults d;
  d.radii_m = {2e-3, 2e-3, 4e-3, 6e-3};
  d.masticToCoarse = 0.85;
  d.binderFilm_um = 8.7;
  return d;
}

// The shell's volume over the particles' volume, for a thickness t in m.
double shellRatio(const FilmDefaults& d, double t) {
  double shell = 0.0, solid = 0.0;
  for (const double r : d.radii_m) {
    shell += std::pow(r + t, 3) - r * r * r;
    solid += r * r * r;
  }
  return shell / solid;
}

FilmReport read(const std::string& film, const FilmDefaults& defaults) {
  io::ScenarioReader reader = io::ScenarioReader::fromString("[contact.film]\n" + film, "s.toml");
  return readCoatedStoneLaws(reader, {}, {}, defaults).report;
}

TEST(FilmSetup, MasticShellHoldsTheMixsMasticOrTheGivenFraction) {
  const FilmDefaults d = twoSizes();
  const FilmReport whole = read("thickness_from = \"mastic-shell\"\n", d);
  EXPECT_NEAR(shellRatio(d, whole.thickness_um * 1e-6), 0.85, 1e-9);
  EXPECT_EQ(whole.shellFraction, 1.0);
  EXPECT_EQ(whole.residual_um, 8.7);  // the binder film stays between the stones

  const FilmReport part = read("thickness_from = \"mastic-shell\"\nshell_fraction = 0.55\n", d);
  EXPECT_NEAR(shellRatio(d, part.thickness_um * 1e-6), 0.55 * 0.85, 1e-9);
  EXPECT_LT(part.thickness_um, whole.thickness_um);
  EXPECT_EQ(part.shellFraction, 0.55);
  EXPECT_NE(part.thicknessSource.find("0.55 of the"), std::string::npos) << part.thicknessSource;
}

TEST(FilmSetup, ShellFractionIsRefusedOutOfRangeOrWithoutAShell) {
  const FilmDefaults d = twoSizes();
  for (const char* bad :
       {"thickness_from = \"mastic-shell\"\nshell_fraction = 0.0\n",
        "thickness_from = \"mastic-shell\"\nshell_fraction = 1.5\n", "shell_fraction = 0.5\n"}) {
    try {
      read(bad, d);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("contact.film.shell_fraction"), std::string::npos)
          << e.what();
    }
  }
}

TEST(FilmSetup, WithoutAMixTheFilmNeedsAThickness) {
  EXPECT_THROW(read("thickness_from = \"mastic-shell\"\n", {}), InputError);
  EXPECT_EQ(read("thickness_um = 20.0\n", {}).thickness_um, 20.0);
}

}  // namespace
}  // namespace hmadem::specimen
