#pragma once
// AASHTO M 323 (Superpave volumetric mix design): the nominal maximum aggregate size and the
// volumetric criteria that go with it, as a mix design report states them. Values from M 323
// Table 6 and its notes (reproduced in the Asphalt Institute's MS-2, 7th ed.): design air voids
// 4.0 %, minimum VMA by nominal size, VFA range by design traffic, dust proportion.

#include <optional>
#include <string>
#include <vector>

#include "hmadem/mix/gradation.hpp"

namespace hmadem::mix {

// M 323 nominal maximum aggregate size: one sieve size larger than the first sieve (of the
// M 323 series 50, 37.5, 25, 19, 12.5, 9.5, 4.75, 2.36 mm, those the gradation lists) to retain
// more than 10 % (pass less than 90 %). Bailey's NMPS takes the gradation's own sieve above
// instead, so the two differ when the gradation skips a standard sieve.
double nominalMaximumSize_mm(const Gradation& gradation);

// Design air voids at N_des (M 323): 4.0 %.
inline constexpr double kDesignAirVoids_pct = 4.0;

// Minimum VMA (%) at the design air voids for a nominal maximum size; nullopt for a size M 323
// does not list.
std::optional<double> minimumVma_pct(double nmas_mm);

// A VFA range (%) for one design traffic level.
struct VfaRange {
  std::string traffic;  // "< 0.3 million ESALs", "0.3 to < 3 million ESALs", ">= 3 million ESALs"
  double min_pct = 0.0;
  double max_pct = 0.0;
};
// The three traffic levels, with the notes for 9.5, 25, 37.5 and 4.75 mm mixes applied.
std::vector<VfaRange> vfaRanges(double nmas_mm);

// Dust proportion (dust-to-effective-binder ratio) P_0.075 / P_be: accepted range [0.6, 1.2];
// [0.9, 2.0] for 4.75 mm mixes.
struct DustRange {
  double min = 0.6;
  double max = 1.2;
};
DustRange dustProportionRange(double nmas_mm);

// The gyratory compaction levels of AASHTO R 35 (Table 1) with the %G_mm limits of M 323
// (Table 6): the specimen must stay at or below `gmmAtNIni_max_pct` at N_ini, reach 96.0 % at
// N_des (4 % air voids) and stay at or below 98.0 % at N_max.
struct GyratoryLevel {
  std::string traffic;  // "< 0.3 million ESALs", ...
  int n_ini = 0;
  int n_des = 0;
  int n_max = 0;
  double gmmAtNIni_max_pct = 0.0;
  double gmmAtNDes_pct = 100.0 - kDesignAirVoids_pct;
  double gmmAtNMax_max_pct = 98.0;
};
// The four levels, lightest traffic first.
std::vector<GyratoryLevel> gyratoryLevels();
// The level whose N_ini, N_des and N_max are these; nullopt when none is.
std::optional<GyratoryLevel> gyratoryLevelOf(int nIni, int nDes, int nMax);

}  // namespace hmadem::mix
