#pragma once
// The parts every scenario shares: mold, particles, contact law and engine settings, read from
// the scenario file into plain definitions (lab units at the edge, SI inside), then turned into a
// Scene with particles generated without overlap in a tall mold.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hmadem/contact/contact_model.hpp"
#include "hmadem/engine/scene.hpp"
#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/mix/mastic_pores.hpp"
#include "hmadem/mix/volumetrics.hpp"
#include "hmadem/motion/size_density_scaling.hpp"
#include "hmadem/motion/time_step.hpp"
#include "hmadem/neighbor/verlet_grid.hpp"
#include "hmadem/specimen/film_setup.hpp"
#include "hmadem/specimen/particle_shapes.hpp"

namespace hmadem::specimen {

enum class MoldShape { Cylinder, Box };

struct MoldDefinition {
  MoldShape shape = MoldShape::Cylinder;
  double diameter_mm = 150.0;  // cylinder inner diameter
  double length_mm = 305.0;    // box inner size along x
  double width_mm = 100.0;     // box inner size along y
  double height_mm = 300.0;    // height of the mold wall; particles are generated inside it
  double crossSection_m2() const;
};

struct ParticleDefinition {
  // From a mix ([mix] file = "..."): the specimen's coarse-aggregate particles, largest first.
  // Otherwise `count` diameters uniform in [diameterMin_mm, diameterMax_mm].
  std::vector<double> diameters_m;
  std::int64_t count = 1000;
  double diameterMin_mm = 4.75;
  double diameterMax_mm = 12.5;  // diameters uniform in [min, max]
  double density_kg_m3 = 2650.0;
  // [particles] generation_solids_fraction: generate the loose specimen at this solids fraction,
  // close to its settled height; 0 (the default): at 0.30 and over at least the mold's height.
  double generationSolidsFraction = 0.0;
};

struct EngineSettings {
  TimeStepRule timeStep;  // time_step_s (0: automatic) and time_step_safety
  double localDamping = 0.3;
  double gravity_m_s2 = 9.81;
  double inertialMassScale = 1.0;
  double skin_mm = 0.0;            // 0: automatic
  SizeDensityScaling sizeScaling;  // size_density_scaling(_cap): the compaction stages' s_p
};

// Volume ratios of fine aggregate and binder to the simulated coarse aggregate (eq. 4-1); zero
// without a mix, so that air voids are 1 − solid fraction.
struct MixRatios {
  mix::VolumeRatios ratios;
  std::string mixFile;             // empty without a mix
  std::vector<std::string> notes;  // what the mix reader assumed (mix::Mix::notes), for log.txt
  std::optional<double> binderFilm_um;  // T_F of the mix (mix/film_thickness.hpp)
  // The mastic's volume limit on the platens (mix/mastic_pores.hpp): `[mix] pore_pressure`
  // (default on), `mastic_bulk_modulus_GPa`, `air_voids_floor_pct`. Unset without a mix or off.
  std::optional<mix::MasticPores> pores;
};

struct SceneDefinition {
  std::uint64_t seed = 1;
  MixRatios mix;
  MoldDefinition mold;
  ParticleDefinition particles;
  ShapeDefinition shape;  // [particles] shape: spheres, or a share of clumps
  ContactModel particleLaw;
  ContactModel wallLaw;
  FilmReport film;  // [contact.film]: the mastic film of CoatedStoneLaw, if any
  EngineSettings engine;
};

MoldDefinition readMold(io::ScenarioReader& reader);
ParticleDefinition readParticles(io::ScenarioReader& reader, const MoldDefinition& mold);
// Reads [mix] file = "..." (relative to the scenario file): the specimen's particles from the
// gradation and the eq. 4-1 ratios. The scenario's [mold] sets the specimen's cross-section.
ParticleDefinition readMixParticles(io::ScenarioReader& reader, const MoldDefinition& mold,
                                    MixRatios& ratios);
// Reads [contact]: the law for particle pairs and for particle–wall contacts. With law = "burgers"
// and a [contact.film] table the law is CoatedStoneLaw, its film defaults from `film`.
void readContactLaws(io::ScenarioReader& reader, ContactModel& particleLaw, ContactModel& wallLaw,
                     const FilmDefaults& film = {}, FilmReport* report = nullptr);
// The film defaults of a specimen: the mastic shell of its particles (diameters in m) for the
// eq. 4-1 ratios, and the mix's binder film.
FilmDefaults filmDefaults(const ParticleDefinition& particles, const MixRatios& mix);
EngineSettings readEngine(io::ScenarioReader& reader);
SceneDefinition readSceneDefinition(io::ScenarioReader& reader);

// Sizes sampled with the seed, placed without overlap in the mold, mold walls added, time step set.
Scene buildScene(const SceneDefinition& definition);
// The laws a scene's time step depends on (motion/time_step.hpp).
StepLaws stepLaws(const Scene& scene);
// The step of `scene`'s particles at inertial mass scale `massScale` under the [engine] rule.
double timeStepAt(const Scene& scene, const EngineSettings& engine, double massScale);
VerletGridSettings neighbourSettings(const EngineSettings& engine);

}  // namespace hmadem::specimen
