#include "hmadem/specimen/scenario_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <random>

#include "hmadem/core/units.hpp"
#include "hmadem/engine/particle_order.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/io/key_order.hpp"
#include "hmadem/mix/film_thickness.hpp"
#include "hmadem/mix/mix_file.hpp"
#include "hmadem/mix/placement.hpp"
#include "hmadem/mix/specimen.hpp"
#include "hmadem/mix/volumetrics.hpp"
#include "hmadem/motion/time_step.hpp"

namespace hmadem::specimen {

using io::IntRange;
using io::Range;

double MoldDefinition::crossSection_m2() const {
  if (shape == MoldShape::Cylinder) {
    const double r = 0.5 * diameter_mm * units::mm;
    return kPi * r * r;
  }
  return length_mm * units::mm * width_mm * units::mm;
}

MoldDefinition readMold(io::ScenarioReader& reader) {
  MoldDefinition mold;
  mold.shape = reader.choice("mold.shape", {"cylinder", "box"}, "cylinder") == "cylinder"
                   ? MoldShape::Cylinder
                   : MoldShape::Box;
  if (mold.shape == MoldShape::Cylinder) {
    mold.diameter_mm = reader.number("mold.diameter_mm", Range::closed(10.0, 1000.0), 150.0);
  } else {
    mold.length_mm = reader.number("mold.length_mm", Range::closed(10.0, 2000.0), 305.0);
    mold.width_mm = reader.number("mold.width_mm", Range::closed(10.0, 2000.0), 100.0);
  }
  mold.height_mm = reader.number("mold.height_mm", Range::closed(10.0, 5000.0), 300.0);
  return mold;
}

ParticleDefinition readParticles(io::ScenarioReader& reader, const MoldDefinition& mold) {
  ParticleDefinition p;
  p.count = reader.integer("particles.count", IntRange::closed(1, 10'000'000));
  p.diameterMin_mm = reader.number("particles.diameter_min_mm", Range::positive());
  p.diameterMax_mm = reader.number("particles.diameter_max_mm", Range::positive());
  io::requireOrder(reader, "particles.diameter_min_mm", p.diameterMin_mm,
                   "particles.diameter_max_mm", p.diameterMax_mm);
  p.density_kg_m3 = reader.number("particles.density_kg_m3", Range::closed(100.0, 20000.0), 2650.0);
  const double narrowest = mold.shape == MoldShape::Cylinder
                               ? mold.diameter_mm
                               : std::min(mold.length_mm, mold.width_mm);
  if (p.diameterMax_mm >= narrowest) {
    throw InputError(
        reader.context("particles.diameter_max_mm",
                       "< the mold's inner size (" + std::to_string(narrowest) + " mm)"),
        "the mold is too small for the largest particle");
  }
  return p;
}

ParticleDefinition readMixParticles(io::ScenarioReader& reader, const MoldDefinition& mold,
                                    MixRatios& ratios) {
  const std::string file = reader.text("mix.file");
  const std::filesystem::path resolved =
      std::filesystem::path(reader.file()).parent_path() / std::filesystem::path(file);
  if (!std::filesystem::exists(resolved)) {
    throw InputError(reader.context("mix.file", "a mix file (path relative to the scenario)"),
                     "no such file: " + resolved.string());
  }
  mix::Mix mixFile = mix::readMixFile(resolved.string());
  // Studies change the cut-off and the specimen height of one mix file from the scenario
  // (`--set mix.cutoff_mm=9.5`, issue 7) instead of copying the file per specimen.
  if (reader.has("mix.cutoff_mm")) {
    const auto& g = mixFile.design.gradation;
    mixFile.design.cutoff_mm =
        reader.number("mix.cutoff_mm", Range::closedOpen(g.smallestSieve_mm(), g.maximumSize_mm()));
  }
  if (mixFile.specimen && reader.has("mix.specimen_height_mm")) {
    mixFile.specimen->height_m =
        reader.number("mix.specimen_height_mm", Range::closed(1.0, 5000.0)) * units::mm;
    mixFile.specimen->mass_kg.reset();
  }
  if (!mixFile.specimen) {
    throw InputError(reader.context("mix.file", "a mix file with a [specimen] table"),
                     resolved.string() + " says nothing about the specimen (mass_g or height_mm)");
  }
  // docs/formats/mix.md: the mold must be wider than the maximum aggregate size. Checked on the
  // gradation, before sampling: a narrow mold's small specimen mass rounds the large bands to no
  // particles at all, which would hide the problem and drop them silently.
  const double maxSize_mm = mixFile.design.gradation.maximumSize_mm();
  const bool cylinder = mold.shape == MoldShape::Cylinder;
  const std::string widthKey = cylinder                          ? "mold.diameter_mm"
                               : mold.width_mm <= mold.length_mm ? "mold.width_mm"
                                                                 : "mold.length_mm";
  const double width_mm = cylinder ? mold.diameter_mm : std::min(mold.length_mm, mold.width_mm);
  if (width_mm <= maxSize_mm) {
    throw InputError(
        reader.context(widthKey, fmt::format("> {:g} mm, the maximum aggregate size of {}",
                                             maxSize_mm, resolved.string())),
        fmt::format("the mold ({:g} mm) is not wider than the mix's maximum aggregate size "
                    "({:g} mm)",
                    width_mm, maxSize_mm));
  }
  mix::SpecimenTarget target = *mixFile.specimen;
  target.shape =
      mold.shape == MoldShape::Cylinder ? mix::SpecimenShape::Cylinder : mix::SpecimenShape::Box;
  target.diameter_m = mold.diameter_mm * units::mm;
  target.length_m = mold.length_mm * units::mm;
  target.width_m = mold.width_mm * units::mm;
  const mix::SpecimenParticles particles = mix::specimenParticles(mixFile.design, target);
  ratios = {mix::volumeRatios(mixFile.design), resolved.string(), mixFile.notes,
            mix::binderFilmThickness_um(mixFile.design), std::nullopt};
  if (reader.boolean("mix.pore_pressure", true)) {
    mix::MasticPores pores;
    pores.ratios = ratios.ratios;
    pores.bulkModulus_GPa = reader.number("mix.mastic_bulk_modulus_GPa", Range::closed(0.01, 100.0),
                                          pores.bulkModulus_GPa);
    pores.floorAirVoids_pct =
        reader.number("mix.air_voids_floor_pct", Range::closedOpen(0.0, 30.0), 0.0);
    ratios.pores = pores;
  }

  ParticleDefinition p;
  p.diameters_m = particles.diameters_m;
  p.count = static_cast<std::int64_t>(p.diameters_m.size());
  p.density_kg_m3 = mixFile.design.particleDensity_kg_m3;
  if (p.diameters_m.empty()) {
    throw InputError(reader.context("mix.file", "a gradation with aggregate above the cut-off"),
                     "the mix gives no particles above its cut-off sieve");
  }
  p.diameterMax_mm = p.diameters_m.front() / units::mm;
  p.diameterMin_mm = p.diameters_m.back() / units::mm;
  const double narrowest = mold.shape == MoldShape::Cylinder
                               ? mold.diameter_mm
                               : std::min(mold.length_mm, mold.width_mm);
  if (p.diameterMax_mm >= narrowest) {
    throw InputError(reader.context("mold.diameter_mm", "> the largest particle"),
                     "the mold is too small for the largest particle of the mix");
  }
  return p;
}

namespace {

LinearLawParameters readLinear(io::ScenarioReader& reader, double friction) {
  LinearLawParameters p;
  p.normalStiffness_N_per_m = reader.number("contact.normal_stiffness_N_per_m", Range::positive(),
                                            p.normalStiffness_N_per_m);
  p.tangentialStiffnessRatio = reader.number("contact.tangential_stiffness_ratio",
                                             Range::closed(0.0, 10.0), p.tangentialStiffnessRatio);
  p.restitution = reader.number("contact.restitution", Range::openClosed(0.0, 1.0), p.restitution);
  p.friction = friction;
  return p;
}

// [contact.burgers]: the continuum Burgers parameters of the mastic (fit-burgers writes this
// table), scaled per contact by R_a + R_b (chapter 2 of the founding document).
BurgersLawParameters readBurgers(io::ScenarioReader& reader, const std::string& frictionKey) {
  BurgersLawParameters p;
  p.E1_MPa = reader.number("contact.burgers.E1_MPa", Range::positive(), p.E1_MPa);
  p.eta1_MPa_s = reader.number("contact.burgers.eta1_MPa_s", Range::positive(), p.eta1_MPa_s);
  p.E2_MPa = reader.number("contact.burgers.E2_MPa", Range::positive(), p.E2_MPa);
  p.eta2_MPa_s = reader.number("contact.burgers.eta2_MPa_s", Range::positive(), p.eta2_MPa_s);
  p.poisson = reader.number("contact.burgers.poisson", Range::open(-1.0, 0.5), p.poisson);
  p.friction_angle_deg =
      reader.number(frictionKey, Range::closedOpen(0.0, 90.0), p.friction_angle_deg);
  return p;
}

}  // namespace

void readContactLaws(io::ScenarioReader& reader, ContactModel& particleLaw, ContactModel& wallLaw,
                     const FilmDefaults& film, FilmReport* report) {
  const std::string law = reader.choice("contact.law", {"linear", "burgers"}, "linear");
  if (law == "burgers") {
    const BurgersLawParameters p = readBurgers(reader, "contact.burgers.friction_angle_deg");
    BurgersLawParameters wall = p;
    wall.friction_angle_deg = reader.number("contact.burgers.wall_friction_angle_deg",
                                            Range::closedOpen(0.0, 90.0), p.friction_angle_deg);
    if (filmRequested(reader)) {
      CoatedStoneLaws coated = readCoatedStoneLaws(reader, p, wall, film);
      particleLaw = coated.particle;
      wallLaw = coated.wall;
      if (report != nullptr) *report = coated.report;
      return;
    }
    particleLaw = BurgersLaw(p);
    wallLaw = BurgersLaw(wall);
    return;
  }
  if (reader.has("contact.film")) {
    throw InputError(reader.context("contact.law", "\"burgers\" with a [contact.film] table"),
                     "the mastic film belongs to the Burgers law");
  }
  const double friction = reader.number("contact.friction", Range::closed(0.0, 10.0), 0.5);
  const double wallFriction =
      reader.number("contact.wall_friction", Range::closed(0.0, 10.0), friction);
  particleLaw = LinearLaw(readLinear(reader, friction));
  wallLaw = LinearLaw(readLinear(reader, wallFriction));
}

EngineSettings readEngine(io::ScenarioReader& reader) {
  EngineSettings e;
  e.timeStep.fixed_s = reader.number("engine.time_step_s", Range::closed(0.0, 1e-2), 0.0);
  e.timeStep.safety = reader.number("engine.time_step_safety", Range::openClosed(0.0, 1.0), 0.2);
  e.localDamping = reader.number("engine.local_damping", Range::closedOpen(0.0, 1.0), 0.3);
  e.gravity_m_s2 = reader.number("engine.gravity_m_s2", Range::closed(0.0, 1000.0), 9.81);
  e.inertialMassScale = reader.number("engine.inertial_mass_scale", Range::closed(1.0, 1e12), 1.0);
  e.skin_mm = reader.number("engine.skin_mm", Range::closed(0.0, 100.0), 0.0);
  e.sizeScaling.enabled = reader.boolean("engine.size_density_scaling", false);
  if (reader.has("engine.size_density_scaling_cap") && !e.sizeScaling.enabled) {
    throw InputError(reader.context("engine.size_density_scaling_cap",
                                    "only with engine.size_density_scaling = true"),
                     "a cap for a size-dependent density scaling that is off");
  }
  e.sizeScaling.cap =
      reader.number("engine.size_density_scaling_cap", Range::closed(1.0, 1e4), e.sizeScaling.cap);
  return e;
}

SceneDefinition readSceneDefinition(io::ScenarioReader& reader) {
  SceneDefinition d;
  d.seed = static_cast<std::uint64_t>(reader.integer("scenario.seed", IntRange::nonNegative(), 1));
  d.mold = readMold(reader);
  d.particles = reader.has("mix.file") ? readMixParticles(reader, d.mold, d.mix)
                                       : readParticles(reader, d.mold);
  if (reader.has("particles.generation_solids_fraction")) {
    d.particles.generationSolidsFraction =
        reader.number("particles.generation_solids_fraction",
                      Range::openClosed(0.0, mix::kPlacementMaxSolidsFraction), 0.0);
  }
  d.shape = readShape(reader);
  readContactLaws(reader, d.particleLaw, d.wallLaw, filmDefaults(d.particles, d.mix), &d.film);
  d.engine = readEngine(reader);
  return d;
}

FilmDefaults filmDefaults(const ParticleDefinition& particles, const MixRatios& mix) {
  FilmDefaults defaults;
  if (mix.mixFile.empty() || particles.diameters_m.empty()) return defaults;
  defaults.radii_m.resize(particles.diameters_m.size());
  for (std::size_t p = 0; p < defaults.radii_m.size(); ++p)
    defaults.radii_m[p] = 0.5 * particles.diameters_m[p];
  defaults.masticToCoarse = mix.ratios.fine_to_coarse + mix.ratios.binder_to_coarse;
  defaults.binderFilm_um = mix.binderFilm_um;
  return defaults;
}

Scene buildScene(const SceneDefinition& definition) {
  const MoldDefinition& mold = definition.mold;
  const ParticleDefinition& pd = definition.particles;

  // Diameters uniform in [min, max], drawn from the seed (a separate stream from placement).
  std::mt19937_64 sizes(definition.seed * 0x9E3779B97F4A7C15ull + 1);
  std::uniform_real_distribution<double> diameter(pd.diameterMin_mm, pd.diameterMax_mm);
  std::vector<double> radii(static_cast<std::size_t>(pd.count));
  for (std::size_t p = 0; p < radii.size(); ++p) {
    radii[p] = pd.diameters_m.empty() ? 0.5 * diameter(sizes) * units::mm : 0.5 * pd.diameters_m[p];
  }

  mix::PlacementRegion region;
  region.shape =
      mold.shape == MoldShape::Cylinder ? mix::RegionShape::Cylinder : mix::RegionShape::Box;
  region.radius_m = 0.5 * mold.diameter_mm * units::mm;
  region.lengthX_m = mold.length_mm * units::mm;
  region.widthY_m = mold.width_mm * units::mm;
  region.bottom_m = 0.0;
  region.height_m = mold.height_mm * units::mm;
  region.growUpward = true;
  if (pd.generationSolidsFraction > 0.0) {  // sized by the solids alone, not by the mold's height
    region.height_m = std::numeric_limits<double>::min();
    region.solidsFraction = pd.generationSolidsFraction;
  }
  // Clumps are placed as their bounding spheres, then built inside them.
  const ShapePlan shapes = planShapes(definition.shape, radii.size(), definition.seed);
  // Coated particles are placed with their films: the mastic takes its volume from the start.
  std::vector<double> placement = shapes.placementRadii(radii);
  const double film = filmThickness(definition.particleLaw);
  for (double& r : placement) r += film;
  const mix::PlacementResult placed = mix::placeSpheres(placement, region, definition.seed);

  Scene scene;
  scene.particles.reserve(radii.size());
  for (std::size_t p = 0; p < radii.size(); ++p) {
    scene.particles.addSphere(placed.centres[p], radii[p], pd.density_kg_m3);
  }
  applyShapes(scene, definition.shape, shapes, definition.seed);
  // Numbered along a Z-order curve, so that neighbours in space are neighbours in memory (the
  // generator's order is by sieve band, at random places): before the first step, so this
  // numbering is the particles' identity for the run (engine/particle_order.hpp).
  renumberParticles(scene, zOrder(scene.particles));
  // The mold wall reaches above the generated column so nothing leaves it while settling.
  const double wallHeight = std::max(mold.height_mm * units::mm, placed.top_m * 1.05);
  if (mold.shape == MoldShape::Cylinder) {
    scene.walls.push_back(makePlane(Vec3::Zero(), Vec3::UnitZ(), "bottom"));
    scene.walls.push_back(makeCylinderMold(region.radius_m, wallHeight, Vec3::Zero(), "mold"));
  } else {
    scene.walls.push_back(
        makeBox(region.lengthX_m, region.widthY_m, wallHeight, Vec3::Zero(), "mold"));
  }
  scene.particleLaw = definition.particleLaw;
  scene.wallLaw = definition.wallLaw;
  scene.gravity = Vec3(0.0, 0.0, -definition.engine.gravity_m_s2);
  scene.localDamping = definition.engine.localDamping;
  scene.inertialMassScale = definition.engine.inertialMassScale;
  scene.dt = timeStepAt(scene, definition.engine, scene.inertialMassScale);
  return scene;
}

StepLaws stepLaws(const Scene& scene) {
  return {scene.particleLaw, scene.walls.empty() ? nullptr : &scene.wallLaw};
}

double timeStepAt(const Scene& scene, const EngineSettings& engine, double massScale) {
  return chooseTimeStep(engine.timeStep, scene.particles, stepLaws(scene), massScale);
}

VerletGridSettings neighbourSettings(const EngineSettings& engine) {
  VerletGridSettings s;
  s.skin_m = engine.skin_mm * units::mm;
  return s;
}

}  // namespace hmadem::specimen
