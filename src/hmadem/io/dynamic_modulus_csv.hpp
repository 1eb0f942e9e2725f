#pragma once
// Reads dynamic modulus test data (DATA.csv of `hmadem fit-burgers`): columns temperature_C,
// frequency_Hz, dynamic_modulus_MPa and optionally phase_angle_deg, one row per test. Other
// columns are ignored. Errors name the file, the column and the line (InputError, exit code 2).

#include <string>

#include "hmadem/rheology/dynamic_modulus_data.hpp"

namespace hmadem::io {

rheology::DynamicModulusData readDynamicModulusCsv(const std::string& path);

}  // namespace hmadem::io
