#pragma once
// specimen.csv: the virtual specimen as one row per sphere, in lab units (mm) for the air-void
// analysis (`hmadem voids --specimen`), spreadsheets and other DEM codes.

#include <string>

#include "hmadem/io/vtk_writer.hpp"

namespace hmadem::io {

// The header row, exactly (docs/formats/outputs.md).
inline constexpr const char* kSpecimenHeader = "x_mm,y_mm,z_mm,radius_mm,body";

// Writes position (m -> mm), radius (m -> mm) and body of every particle; `particles.radius`
// must be given, a missing `body` is written as -1. Values keep full double precision.
// Throws std::invalid_argument on mismatched sizes, std::runtime_error when it cannot write.
void writeSpecimenCsv(const std::string& path, const ParticleView& particles);

}  // namespace hmadem::io
