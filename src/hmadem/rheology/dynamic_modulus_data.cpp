#include "hmadem/rheology/dynamic_modulus_data.hpp"

#include <algorithm>
#include <cmath>

#include "hmadem/core/error.hpp"
#include "hmadem/rheology/master_curve.hpp"

namespace hmadem::rheology {

bool DynamicModulusData::hasPhaseAngle() const {
  return !points.empty() &&
         std::all_of(points.begin(), points.end(), [](const auto& p) { return p.phaseAngle_deg; });
}

std::vector<double> DynamicModulusData::temperatures() const {
  std::vector<double> all;
  for (const auto& p : points) all.push_back(p.temperature_C);
  std::sort(all.begin(), all.end());
  std::vector<double> distinct;
  for (double t : all) {
    if (distinct.empty() || t - distinct.back() > 0.05) distinct.push_back(t);
  }
  return distinct;
}

double DynamicModulusData::minFrequency_Hz() const {
  double f = INFINITY;
  for (const auto& p : points) f = std::min(f, p.frequency_Hz);
  return f;
}

double DynamicModulusData::maxFrequency_Hz() const {
  double f = 0.0;
  for (const auto& p : points) f = std::max(f, p.frequency_Hz);
  return f;
}

void checkDynamicModulusData(const DynamicModulusData& data) {
  if (data.points.empty()) {
    throw InputError({data.source, "", std::nullopt, "at least one data row"}, "no data rows");
  }
  for (const auto& p : data.points) {
    if (!(p.frequency_Hz > 0.0) || !std::isfinite(p.frequency_Hz)) {
      throw InputError({data.source, "frequency_Hz", p.line, "> 0 Hz"},
                       "non-positive frequency " + std::to_string(p.frequency_Hz));
    }
    if (!(p.modulus_MPa > 0.0) || !std::isfinite(p.modulus_MPa)) {
      throw InputError({data.source, "dynamic_modulus_MPa", p.line, "> 0 MPa"},
                       "non-positive modulus " + std::to_string(p.modulus_MPa));
    }
    if (!(p.temperature_C > -kCelsiusToKelvin) || !std::isfinite(p.temperature_C)) {
      throw InputError({data.source, "temperature_C", p.line, "> -273.15 °C"},
                       "temperature below absolute zero");
    }
    if (p.phaseAngle_deg && !(*p.phaseAngle_deg > 0.0 && *p.phaseAngle_deg < 90.0)) {
      throw InputError({data.source, "phase_angle_deg", p.line, "0 < phase angle < 90 degrees"},
                       "phase angle " + std::to_string(*p.phaseAngle_deg) + " out of range");
    }
  }
}

}  // namespace hmadem::rheology
