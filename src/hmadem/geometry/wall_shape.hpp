#pragma once
// The closed set of wall shapes. A variant rather than a base class: the engine visits it once
// per wall and batch, and the sphere loop inside is a direct call (STYLE.md habit 2).

#include <variant>

#include "hmadem/geometry/box_wall.hpp"
#include "hmadem/geometry/cylinder_wall.hpp"
#include "hmadem/geometry/mesh_wall.hpp"
#include "hmadem/geometry/plane_wall.hpp"
#include "hmadem/geometry/plate_wall.hpp"

namespace hmadem {

using WallShape = std::variant<PlaneWall, PlateWall, CylinderWall, BoxWall, MeshWall>;

}  // namespace hmadem
