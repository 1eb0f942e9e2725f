#pragma once
// Dynamic modulus test results (section 3.3 of the founding document): |E*| and optionally the
// phase angle at each test temperature and loading frequency, as read from DATA.csv.

#include <optional>
#include <string>
#include <vector>

namespace hmadem::rheology {

struct DynamicModulusPoint {
  double temperature_C = 0.0;
  double frequency_Hz = 0.0;
  double modulus_MPa = 0.0;              // |E*| (eq. 3.17)
  std::optional<double> phaseAngle_deg;  // φ (eq. 3.21), when measured
  int line = 0;                          // 1-based line of the source file, for messages
};

struct DynamicModulusData {
  std::string source;  // file the points came from, for messages
  std::vector<DynamicModulusPoint> points;

  bool hasPhaseAngle() const;
  // Distinct test temperatures, ascending (temperatures within 0.05 °C count as one).
  std::vector<double> temperatures() const;
  double minFrequency_Hz() const;
  double maxFrequency_Hz() const;
};

// Throws InputError naming the file, the column and the line of the first point with a
// non-positive modulus or frequency, a phase angle outside (0, 90) degrees, a temperature below
// absolute zero, or when there is no point at all.
void checkDynamicModulusData(const DynamicModulusData& data);

}  // namespace hmadem::rheology
