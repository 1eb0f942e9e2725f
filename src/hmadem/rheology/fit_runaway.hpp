#pragma once
// A least-squares fit can converge and still not be determined by the data: a parameter runs off
// to a limit where the model degenerates (issue 17, item 5: WLF with C1 ≈ 2e7, C2 ≈ 1.5e8 from
// three temperatures is a straight line in T, its two constants no longer separate), or stops at
// the edge of the search box. These functions say which, in words a user can act on; a fit with
// such a parameter reports no standard errors (they would describe the box, not the data).

#include <string>
#include <vector>

#include "hmadem/rheology/master_curve.hpp"

namespace hmadem::rheology {

// The search box of the sigmoid (delta, alpha, beta, gamma), see master_curve_fit.cpp.
inline constexpr double kSigmoidLowerBound[4] = {-5.0, 1e-3, -30.0, -5.0};
inline constexpr double kSigmoidUpperBound[4] = {10.0, 15.0, 30.0, 0.0};

// WLF is treated as having reached its linear limit when over the tested temperatures the
// curvature term |T − T_ref| / C2 stays below this (log a_T then departs from a straight line by
// less than 1 %).
inline constexpr double kWlfLinearLimit = 0.01;

// One sentence per parameter of the master curve that ran off or stopped at the search box
// (empty when none did). `temperatures` are the tested ones; `wlfLowestC2` the lower bound the
// fit put on C2 (the pole kept below the lowest temperature).
std::vector<std::string> masterCurveRunaways(const MasterCurve& curve,
                                             const std::vector<double>& temperatures_C,
                                             double wlfLowestC2);

// One sentence per Burgers parameter (E1, η1, E2, η2, MPa and MPa·s) that ran off to the limits
// of its search (ln p at ln start ± `span`, the box the fit searched).
std::vector<std::string> burgersRunaways(const double logParameters[4], const double logStarts[4],
                                         double span, double low_Hz, double high_Hz);

}  // namespace hmadem::rheology
