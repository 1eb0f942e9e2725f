#include "hmadem/geometry/wall_factory.hpp"

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "hmadem/core/error.hpp"
#include "hmadem/geometry/stl_reader.hpp"

namespace hmadem {
namespace {

void requirePositive(double value, const char* key) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError({"", key, std::nullopt, "> 0 and finite"},
                     "wall size " + std::to_string(value) + " is not usable");
  }
}

void requireDirection(const Vec3& direction, const char* key) {
  if (!direction.allFinite() || direction.norm() == 0.0) {
    throw InputError({"", key, std::nullopt, "a non-zero finite vector"}, "no direction given");
  }
}

Wall placed(std::string name, WallShape shape, const Vec3& position, const Quat& orientation) {
  Wall wall;
  wall.name = std::move(name);
  wall.shape = std::move(shape);
  wall.pose.position = position;
  wall.pose.orientation = orientation;
  return wall;
}

}  // namespace

Wall makePlane(const Vec3& point, const Vec3& normal, std::string name) {
  requireDirection(normal, "normal");
  return placed(std::move(name), PlaneWall{}, point, orientationFromNormal(normal));
}

Wall makePlate(const Vec3& centre, const Vec3& normal, double halfX, double halfY,
               std::string name) {
  requireDirection(normal, "normal");
  requirePositive(halfX, "halfX");
  requirePositive(halfY, "halfY");
  return placed(std::move(name), PlateWall{halfX, halfY, false}, centre,
                orientationFromNormal(normal));
}

Wall makePlate(const Vec3& centre, const Vec3& normal, const Vec3& xAxis, double halfX,
               double halfY, bool twoSided, std::string name) {
  requireDirection(normal, "normal");
  requireDirection(xAxis, "xAxis");
  requirePositive(halfX, "halfX");
  requirePositive(halfY, "halfY");
  return placed(std::move(name), PlateWall{halfX, halfY, twoSided}, centre,
                orientationFromNormal(normal, xAxis));
}

Wall makeCylinderMold(double radius, double height, const Vec3& base, std::string name) {
  return makeCylinderMold(radius, height, base, Vec3::UnitZ(), std::move(name));
}

Wall makeCylinderMold(double radius, double height, const Vec3& base, const Vec3& axis,
                      std::string name) {
  requirePositive(radius, "radius");
  requirePositive(height, "height");
  requireDirection(axis, "axis");
  return placed(std::move(name), CylinderWall{radius, height}, base, orientationFromNormal(axis));
}

Wall makeBox(double lengthX, double widthY, double height, const Vec3& baseCentre,
             std::string name) {
  requirePositive(lengthX, "lengthX");
  requirePositive(widthY, "widthY");
  requirePositive(height, "height");
  return placed(std::move(name), BoxWall{lengthX, widthY, height}, baseCentre, Quat::Identity());
}

TriangleMesh facetedCylinderMesh(double radius, double height, int facets) {
  requirePositive(radius, "radius");
  requirePositive(height, "height");
  if (facets < 3) {
    throw InputError({"", "facets", std::nullopt, ">= 3"},
                     std::to_string(facets) + " facets cannot close a mold");
  }
  const double step = 2.0 * kPi / facets;
  // Corners half a step either side of each plate's centre line, at the circumradius.
  const double corner = radius / std::cos(0.5 * step);
  std::vector<Vec3> vertices;
  for (int k = 0; k < facets; ++k) {
    const double angle = (k + 0.5) * step;
    vertices.emplace_back(corner * std::cos(angle), corner * std::sin(angle), 0.0);
    vertices.emplace_back(corner * std::cos(angle), corner * std::sin(angle), height);
  }
  std::vector<TriangleIndices> triangles;
  const auto n = static_cast<std::uint32_t>(facets);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % n), t1 = b1 + 1;
    triangles.push_back({b0, t1, b1});  // wound so the right-hand normal points to the axis
    triangles.push_back({b0, t0, t1});
  }
  return TriangleMesh(std::move(vertices), std::move(triangles));
}

Wall makeFacetedCylinder(double radius, double height, int facets) {
  return makeFacetedCylinder(radius, height, facets, Vec3::Zero());
}

Wall makeFacetedCylinder(double radius, double height, int facets, const Vec3& base,
                         std::string name) {
  Wall wall = makeMesh(facetedCylinderMesh(radius, height, facets), std::move(name));
  wall.pose.position = base;
  return wall;
}

Wall makeMesh(TriangleMesh mesh, std::string name) {
  return placed(std::move(name), MeshWall{std::make_shared<const TriangleMesh>(std::move(mesh))},
                Vec3::Zero(), Quat::Identity());
}

Wall makeMeshFromStl(const std::filesystem::path& file, double metresPerUnit, std::string name) {
  return makeMesh(readStl(file, metresPerUnit), std::move(name));
}

}  // namespace hmadem
