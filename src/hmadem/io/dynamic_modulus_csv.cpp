#include "hmadem/io/dynamic_modulus_csv.hpp"

#include "hmadem/io/csv_reader.hpp"

namespace hmadem::io {

rheology::DynamicModulusData readDynamicModulusCsv(const std::string& path) {
  const CsvTable table = CsvTable::read(path);
  const auto& temperature = table.column("temperature_C");
  const auto& frequency = table.column("frequency_Hz");
  const auto& modulus = table.column("dynamic_modulus_MPa");
  const bool hasPhase = table.has("phase_angle_deg");
  rheology::DynamicModulusData data;
  data.source = path;
  for (std::size_t i = 0; i < table.rows(); ++i) {
    rheology::DynamicModulusPoint p;
    p.temperature_C = temperature[i];
    p.frequency_Hz = frequency[i];
    p.modulus_MPa = modulus[i];
    if (hasPhase) p.phaseAngle_deg = table.column("phase_angle_deg")[i];
    p.line = table.lineOf(i);
    data.points.push_back(p);
  }
  rheology::checkDynamicModulusData(data);
  return data;
}

}  // namespace hmadem::io
