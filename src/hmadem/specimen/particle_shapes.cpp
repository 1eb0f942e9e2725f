#include "hmadem/specimen/particle_shapes.hpp"

#include <algorithm>
#include <filesystem>
#include <random>

#include "hmadem/engine/clump_builder.hpp"
#include "hmadem/io/clump_template_file.hpp"

namespace hmadem::specimen {

ShapeDefinition readShape(io::ScenarioReader& reader) {
  ShapeDefinition d;
  const std::string shape =
      reader.choice("particles.shape", {"sphere", "elongated-2", "elongated-3", "file"}, "sphere");
  if (shape == "sphere") return d;
  d.share = reader.number("particles.shape_share", io::Range::closed(0.0, 1.0), 1.0);
  if (shape == "file") {
    const std::filesystem::path file = reader.text("particles.shape_file");
    const std::filesystem::path resolved =
        file.is_absolute() ? file : std::filesystem::path(reader.file()).parent_path() / file;
    d.clump = io::readClumpShape(resolved.string());
  } else {
    d.clump = elongatedClumpShape(shape == "elongated-2" ? 2.0 : 3.0);
  }
  return d;
}

std::vector<double> ShapePlan::placementRadii(const std::vector<double>& radii) const {
  std::vector<double> out = radii;
  for (std::size_t p = 0; p < out.size() && p < clumped.size(); ++p) {
    if (clumped[p] != 0) out[p] *= boundingFactor;
  }
  return out;
}

ShapePlan planShapes(const ShapeDefinition& shape, std::size_t grains, std::uint64_t seed) {
  ShapePlan plan;
  plan.clumped.assign(grains, 0);
  if (!shape.clump) return plan;
  const ClumpShape& c = *shape.clump;
  double reach = 0.0;
  for (std::size_t m = 0; m < c.members(); ++m) {
    reach = std::max(reach, c.offset[m].norm() + c.radius[m]);
  }
  plan.boundingFactor = 2.0 * reach;                      // D_e = 1 in the template
  std::mt19937_64 rng(seed * 0x2545F4914F6CDD1Dull + 7);  // its own stream
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (auto& flag : plan.clumped) flag = unit(rng) < shape.share ? 1 : 0;
  return plan;
}

void applyShapes(Scene& scene, const ShapeDefinition& shape, const ShapePlan& plan,
                 std::uint64_t seed) {
  if (!shape.clump) return;
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 13);
  for (std::size_t p = 0; p < plan.clumped.size(); ++p) {
    const Quat q = randomOrientation(rng);
    if (plan.clumped[p] != 0) replaceSphereByClump(scene, p, *shape.clump, q);
  }
}

}  // namespace hmadem::specimen
