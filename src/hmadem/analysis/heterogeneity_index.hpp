#pragma once
// Heterogeneity index of the air voids of a specimen's layers or regions (eq. 7.1 of the founding
// document, after Thyagarajan 2010): HI = (1/M)·Σ|V_i − V_avg| / V_avg, V_avg the mean of the V_i.
// 0 for a uniform specimen. Undefined (NaN) when V_avg ≤ 0 or there are no values.

#include <vector>

namespace hmadem::analysis {

double heterogeneityIndex(const std::vector<double>& airVoids);

}  // namespace hmadem::analysis
