#pragma once
// Vector types of the engine: double precision throughout (DESIGN.md "Numbers").

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace hmadem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace hmadem
