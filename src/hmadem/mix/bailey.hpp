#pragma once
// The Bailey method of gradation analysis (Vavrik et al. 2002, TRB Circular E-C044; chapter 7 of
// the founding document): control sieves derived from the nominal maximum particle size (NMPS)
// and three ratios that describe how the coarse and fine fractions pack.
//
//   NMPS  one sieve larger than the first sieve that retains more than 10 % (cumulative, i.e. the
//         first sieve passing less than 90 %), as in Superpave
//   half sieve = 0.5·NMPS (the standard sieve when within 3 %: 18.75 → 19; 12.5 → 6.25 read by
//   interpolation);  PCS = standard sieve nearest 0.22·NMPS;
//   SCS = nearest 0.22·PCS;  TCS = nearest 0.22·SCS   ("nearest" on a log axis)
//   CA  = (P_half − P_PCS) / (100 − P_half)   (seed ch. 7)
//   FAc = P_SCS / P_PCS,   FAf = P_TCS / P_SCS
// P at a control sieve the gradation does not list is read from its log interpolation.

#include <optional>

#include "hmadem/mix/gradation.hpp"

namespace hmadem::mix {

struct BaileySieves {
  double nmps_mm = 0.0;
  double half_mm = 0.0;
  double pcs_mm = 0.0;  // primary control sieve: coarse/fine aggregate break
  double scs_mm = 0.0;
  double tcs_mm = 0.0;
};

struct BaileyRatios {
  BaileySieves sieves;
  double ca = 0.0;
  std::optional<double> faCoarse;  // absent when the gradation stops above the SCS
  std::optional<double> faFine;    // absent when the gradation stops above the TCS
};

BaileySieves baileySieves(const Gradation& gradation);
BaileyRatios baileyRatios(const Gradation& gradation);

// The gradation reshaped to a target CA ratio, keeping the aggregate above the half sieve and the
// FAc and FAf ratios: P_PCS' = P_half − CA·(100 − P_half) (the CA definition solved for P_PCS);
// sieves at or below the PCS are scaled by P_PCS'/P_PCS (ratios of passing below the PCS, hence
// FAc and FAf, unchanged); sieves between the half sieve and the PCS are mapped linearly between
// their new end values (monotone when the original is). Throws InputError when the target needs
// P_PCS' outside [0, P_half].
Gradation gradationForCaRatio(const Gradation& gradation, double targetCa);

}  // namespace hmadem::mix
