#pragma once
// Lab units at the edges, SI inside the engine. Every conversion goes through these names.

namespace hmadem::units {

inline constexpr double mm = 1e-3;                             // m per mm
inline constexpr double um = 1e-6;                             // m per µm
inline constexpr double kPa = 1e3;                             // Pa per kPa
inline constexpr double MPa = 1e6;                             // Pa per MPa
inline constexpr double GPa = 1e9;                             // Pa per GPa
inline constexpr double g = 1e-3;                              // kg per gram
inline constexpr double deg = 3.14159265358979323846 / 180.0;  // rad per degree
inline constexpr double rpm = 1.0 / 60.0;  // Hz per revolution (or gyration) per minute

inline constexpr double toMm(double metres) {
  return metres / mm;
}
inline constexpr double toKPa(double pascals) {
  return pascals / kPa;
}

}  // namespace hmadem::units
