#include "hmadem/mix/superpave_criteria.hpp"

#include <array>
#include <cmath>

namespace hmadem::mix {
namespace {

bool sameSieve(double a, double b) {
  return std::abs(a - b) <= 1e-3 * std::max(a, b);
}

// The sieves of M 323's gradation control table (Table 3), largest first: 50 mm is the maximum
// size of a 37.5 mm mix, the largest nominal size M 323 has.
constexpr std::array<double, 8> kM323Sieves_mm = {50.0, 37.5, 25.0, 19.0, 12.5, 9.5, 4.75, 2.36};

}  // namespace

double nominalMaximumSize_mm(const Gradation& gradation) {
  for (std::size_t i = 1; i < kM323Sieves_mm.size(); ++i) {
    const double sieve = kM323Sieves_mm[i];
    bool listed = false;
    for (double s : gradation.sieves_mm()) listed = listed || sameSieve(s, sieve);
    if (listed && gradation.percentPassing(sieve) < 90.0) return kM323Sieves_mm[i - 1];
  }
  // Everything passes 90 % of every listed M 323 sieve: the finest nominal size M 323 has.
  return 4.75;
}

std::optional<double> minimumVma_pct(double nmas_mm) {
  struct Row {
    double nmas_mm, vma_pct;
  };
  static constexpr std::array<Row, 6> kTable = {
      {{37.5, 11.0}, {25.0, 12.0}, {19.0, 13.0}, {12.5, 14.0}, {9.5, 15.0}, {4.75, 16.0}}};
  for (const Row& row : kTable) {
    if (sameSieve(row.nmas_mm, nmas_mm)) return row.vma_pct;
  }
  return std::nullopt;
}

std::vector<VfaRange> vfaRanges(double nmas_mm) {
  std::vector<VfaRange> ranges = {{"< 0.3 million ESALs", 70.0, 80.0},
                                  {"0.3 to < 3 million ESALs", 65.0, 78.0},
                                  {">= 3 million ESALs", 65.0, 75.0}};
  // M 323 Table 6 notes.
  if (sameSieve(nmas_mm, 9.5)) ranges[2] = {ranges[2].traffic, 73.0, 76.0};
  if (sameSieve(nmas_mm, 4.75)) ranges[2] = {ranges[2].traffic, 75.0, 78.0};
  if (sameSieve(nmas_mm, 25.0)) ranges[0].min_pct = 67.0;
  if (sameSieve(nmas_mm, 37.5)) {
    for (VfaRange& r : ranges) r.min_pct = 64.0;
  }
  return ranges;
}

DustRange dustProportionRange(double nmas_mm) {
  return sameSieve(nmas_mm, 4.75) ? DustRange{0.9, 2.0} : DustRange{0.6, 1.2};
}

std::vector<GyratoryLevel> gyratoryLevels() {
  return {{"< 0.3 million ESALs", 6, 50, 75, 91.5},
          {"0.3 to < 3 million ESALs", 7, 75, 115, 90.5},
          {"3 to < 30 million ESALs", 8, 100, 160, 89.0},
          {">= 30 million ESALs", 9, 125, 205, 89.0}};
}

std::optional<GyratoryLevel> gyratoryLevelOf(int nIni, int nDes, int nMax) {
  for (const GyratoryLevel& level : gyratoryLevels()) {
    if (level.n_ini == nIni && level.n_des == nDes && level.n_max == nMax) return level;
  }
  return std::nullopt;
}

}  // namespace hmadem::mix
