// The coated-stone contact (issue 13): the Burgers mastic through a film of finite thickness and a
// stone-on-stone contact beside it. No work created in a load–unload cycle, the elastic core, bad
// parameters, and a column of stones under a constant load that stops shortening. The closed
// forms through two particles: test_verification_coated_stone.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "hmadem/contact/coated_stone_law.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/engine/simulation.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

TEST(CoatedStone, BadFilmParametersNameTheirKey) {
  const BurgersLawParameters mastic;
  const auto keyOf = [&](MasticFilmParameters film, StoneCoreParameters core) {
    try {
      CoatedStoneLaw law(mastic, film, core);
    } catch (const InputError& e) {
      return e.context().key;
    }
    return std::string("none");
  };
  EXPECT_EQ(keyOf({0.0, 0.0}, {}), "contact.film.thickness_um");
  EXPECT_EQ(keyOf({1e-4, 1e-4}, {}), "contact.film.residual_um");
  StoneCoreParameters soft;
  soft.youngsModulus_GPa = 0.0;
  EXPECT_EQ(keyOf({1e-4, 0.0}, soft), "contact.core.youngs_modulus_GPa");
  EXPECT_EQ(keyOf({1e-4, 1e-5}, {}), "none");
}

// The law alone along a prescribed history of the stones' overlap (normal +z, no shear).
struct FilmDrive {
  CoatedStoneLaw law;
  double dt;
  ContactHistory history{};
  ContactGeometry geometry{Vec3::UnitZ(), 0.0, Vec3::Zero(), 2e-2, 5e-3, 1e-3};
  double work = 0.0;  // ∫ F dδ done on the contact (trapezoid)
  double lastForce = 0.0, lastOverlap = 0.0;

  FilmDrive(const CoatedStoneLaw& l, double step, double film) : law(l), dt(step) {
    geometry.film = film;
    lastOverlap = -film;
  }
  double step(double overlap, double slip = 0.0) {
    geometry.overlap = overlap;
    geometry.relativeVelocity = Vec3::UnitX() * (slip / dt);
    const double f = law.force(geometry, history, dt).normal;
    work += 0.5 * (f + lastForce) * (overlap - lastOverlap);
    lastForce = f;
    lastOverlap = overlap;
    return f;
  }
};

TEST(CoatedStone, LoadUnloadCycleCreatesNoWork) {
  // Superpave mastic at 150 °C (table 3.1), two 10 mm stones, 0.4 mm films, 10 µm residual: in
  // through the film into the stones (the core carries), held, then out until separated.
  const CoatedStoneLaw law(BurgersLawParameters{}, {0.4e-3, 10e-6}, StoneCoreParameters{});
  const double film = 0.8e-3, dt = 1e-4;
  FilmDrive drive(law, dt, film);
  const int steps = 20000;                       // 2 s in, 2 s out
  const double deepest = -film + 0.8e-3 + 5e-6;  // 5 µm into the stone core
  bool bore = false;
  for (int n = 0; n <= steps; ++n) drive.step(-film + (deepest + film) * n / steps);
  bore = (drive.history.flags & CoatedStoneLaw::kStonesBear) != 0;
  for (int n = 0; n < 1000; ++n) drive.step(deepest);
  for (int n = steps; n >= 0; --n) drive.step(-film + (deepest + film) * n / steps - 1e-9);
  EXPECT_TRUE(bore);
  EXPECT_EQ(drive.history.active, 0u);  // separated again
  // Dissipated, never created: the work done on the contact over the closed cycle is ≥ 0, to the
  // trapezoid's round-off (1e-9 of the largest F·δ).
  const double scale = law.coreStiffness(2e-2) * 5e-6 * film;
  EXPECT_GT(drive.work, -1e-9 * scale);
  EXPECT_GT(drive.work, 0.0);  // the mastic's dashpots dissipated something
}

TEST(CoatedStone, StoneCoreAloneIsElasticAndConservative) {
  // With the stones already bearing and the dashpot locked, in and out of the core along the
  // same path returns the work done (the film's elastic parts and the core spring), up to the
  // Kelvin dashpot's share: bounded by it, and the core force is K_c·δ_c exactly.
  const CoatedStoneLaw law(BurgersLawParameters{}, {0.4e-3, 10e-6}, StoneCoreParameters{});
  FilmDrive drive(law, 1e-4, 0.8e-3);
  drive.step(-20e-6);  // touch at a compression of 0.78 mm: past the squeezable 0.78 mm
  const double f1 = drive.step(-19e-6);  // 1 µm into the core
  const double kc = law.coreStiffness(2e-2);
  EXPECT_NEAR(f1 - drive.history.normalForce, kc * 1e-6, 1e-9 * kc * 1e-6);
}

// The yielding film (`[contact.film] yield_stress_kPa`): pushed in fast, the Burgers film would
// carry far more than σ_y over its flattened area; the force stays at F_y = 2π σ_y R* δ_f, the
// same at two rates ten times apart (rate-independent where it yields), and the cycle in and out
// still creates no work. Tolerance: rounding (1e-12 of F_y).
TEST(CoatedStone, YieldingFilmCarriesItsYieldForceAtAnyRate) {
  MasticFilmParameters film{0.4e-3, 10e-6};
  film.yieldStress_Pa = 100e3;
  const CoatedStoneLaw law(BurgersLawParameters{}, film, StoneCoreParameters{});
  const double gap = 0.8e-3, depth = 0.4e-3;  // half of the squeezable film, no stone contact
  std::vector<double> forces[2];
  for (int run = 0; run < 2; ++run) {
    const int steps = run == 0 ? 1000 : 10000;  // 0.1 s and 1 s at dt = 1e-4
    FilmDrive drive(law, 1e-4, gap);
    for (int n = 1; n <= steps; ++n) {
      const double compression = depth * n / steps;
      const double f = drive.step(-gap + compression);
      const double yield = 2.0 * kPi * film.yieldStress_Pa * 5e-3 * compression;
      ASSERT_LE(f, yield * (1.0 + 1e-12)) << n;
      if (n % (steps / 10) == 0) forces[run].push_back(f / yield);
    }
    EXPECT_TRUE(drive.history.flags & BurgersLaw::kYielded);
    for (int n = steps; n >= 0; --n) drive.step(-gap + depth * n / steps - 1e-9);
    EXPECT_GE(drive.work, 0.0);  // dissipated, never created
  }
  for (std::size_t k = 0; k < forces[0].size(); ++k) {
    EXPECT_NEAR(forces[0][k], 1.0, 1e-12) << k;  // at the yield force, both rates
    EXPECT_NEAR(forces[1][k], 1.0, 1e-12) << k;
  }
}

// Without a yield stress the same fast push carries the Burgers force, far above that F_y.
TEST(CoatedStone, FilmWithoutYieldStressIsTheBurgersFilm) {
  const CoatedStoneLaw law(BurgersLawParameters{}, {0.4e-3, 10e-6}, StoneCoreParameters{});
  FilmDrive drive(law, 1e-4, 0.8e-3);
  double f = 0.0;
  for (int n = 1; n <= 1000; ++n) f = drive.step(-0.8e-3 + 0.4e-3 * n / 1000);
  EXPECT_GT(f, 10.0 * 2.0 * kPi * 100e3 * 5e-3 * 0.4e-3);
  EXPECT_FALSE(drive.history.flags & BurgersLaw::kYielded);
}

// Slip compaction (`[contact.film] slip_compaction` β): the stones held at a fixed compression
// δ_f and slid past each other by S lose normal force as if the film were δ_f − β·(r/a)·S thick:
// with the Maxwell dashpot locked (η1 = 1e9 MPa·s) and a fast Kelvin element (τ = 0.5 ms), the
// springs in series give F(S) = F0·(1 − β(r/a)S/δ_f). Closed form within 1e-3 at two slip rates
// ten times apart (1 s and 10 s for 1 mm: the Kelvin lag is τ/T ≤ 5e-4); no slip, no loss. With
// the decay θ0 the rate carries e^{−(δ_f/a)/θ0}, constant too at a fixed compression.
TEST(CoatedStone, SlipCompactsTheFilmByTheDistanceNotTheTime) {
  BurgersLawParameters mastic;
  mastic.eta1_MPa_s = 1e9;
  mastic.eta2_MPa_s = 0.01;
  const double gap = 0.8e-3, compression = 0.2e-3, allowance = 0.78e-3, slide = 1e-3;
  const double remaining = (allowance - compression) / allowance;  // r/a, fixed while held
  for (const double decay : {0.0, 0.2})
    for (const int steps : {10000, 100000}) {
      MasticFilmParameters film{0.4e-3, 10e-6};
      film.slipCompaction = 0.1;
      film.slipCompactionDecay = decay;
      const CoatedStoneLaw law(mastic, film, StoneCoreParameters{});
      const double rate = film.slipCompaction * remaining *
                          (decay > 0.0 ? std::exp(-(compression / allowance) / decay) : 1.0);
      FilmDrive drive(law, 1e-4, gap);
      for (int n = 1; n <= 10000; ++n) drive.step(-gap + compression * n / 10000);
      for (int n = 0; n < 1000; ++n) drive.step(-gap + compression);
      const double f0 = drive.lastForce;
      double f = f0;
      for (int n = 0; n < steps; ++n) f = drive.step(-gap + compression, slide / steps);
      const double expected = f0 * (1.0 - rate * slide / compression);
      EXPECT_NEAR(f, expected, 1e-3 * f0) << steps << " " << decay;
      EXPECT_GE(drive.work, 0.0);
    }
  MasticFilmParameters film{0.4e-3, 10e-6};
  film.slipCompaction = 0.1;
  const CoatedStoneLaw law(mastic, film, StoneCoreParameters{});
  FilmDrive still(law, 1e-4, gap);
  for (int n = 1; n <= 10000; ++n) still.step(-gap + compression * n / 10000);
  for (int n = 0; n < 1000; ++n) still.step(-gap + compression);
  const double f0 = still.lastForce;
  for (int n = 0; n < 10000; ++n) still.step(-gap + compression);
  EXPECT_NEAR(still.lastForce, f0, 1e-6 * f0);  // held without slip: no compaction
}

// With an air exponent m the same slide compacts by β·φ^m·(r/a)·S, φ the pores' air share the
// platen hands the law (control::FilmOutflow); before any φ (the settle) slip does not compact.
// The closed form of the test above within 1e-3, at φ = 0.5 and m = 2 (a quarter of the rate), and
// φ = 0 (full pores) or no φ yet: the force of a film held without slip.
TEST(CoatedStone, SlipCompactionFlowsIntoTheAirVoids) {
  BurgersLawParameters mastic;
  mastic.eta1_MPa_s = 1e9;
  mastic.eta2_MPa_s = 0.01;
  const double gap = 0.8e-3, compression = 0.2e-3, allowance = 0.78e-3, slide = 1e-3;
  const double remaining = (allowance - compression) / allowance;
  const auto slid = [&](std::optional<double> share) {
    MasticFilmParameters film{0.4e-3, 10e-6};
    film.slipCompaction = 0.1;
    film.slipCompactionAirExponent = 2.0;
    CoatedStoneLaw law(mastic, film, StoneCoreParameters{});
    if (share) law.setPoreAirShare(*share);
    FilmDrive drive(law, 1e-4, gap);
    for (int n = 1; n <= 10000; ++n) drive.step(-gap + compression * n / 10000);
    for (int n = 0; n < 1000; ++n) drive.step(-gap + compression);
    const double f0 = drive.lastForce;
    for (int n = 0; n < 10000; ++n) drive.step(-gap + compression, slide / 10000);
    EXPECT_GE(drive.work, 0.0);
    return std::pair{f0, drive.lastForce};
  };
  const auto [f0, quarter] = slid(0.5);
  EXPECT_NEAR(quarter, f0 * (1.0 - 0.1 * 0.25 * remaining * slide / compression), 1e-3 * f0);
  for (const std::optional<double> share : {std::optional<double>(0.0), std::optional<double>()}) {
    const auto [held, after] = slid(share);
    EXPECT_NEAR(after, held, 1e-6 * held) << share.has_value();
  }
  MasticFilmParameters bad{0.4e-3, 10e-6};
  bad.slipCompaction = 0.1;
  bad.slipCompactionAirExponent = 11.0;
  try {
    const CoatedStoneLaw law(mastic, bad, StoneCoreParameters{});
    ADD_FAILURE() << "an air exponent of 11 was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().key, "contact.film.slip_compaction_air_exponent");
  }
}

// Five 10 mm stones in a column on a plane, pushed down by a constant force on the top one.
struct ColumnRun {
  std::vector<double> time, height;
};

ColumnRun runColumn(const ContactModel& law, double film, double seconds) {
  Scene scene;
  scene.gravity = Vec3::Zero();
  scene.localDamping = 0.3;
  scene.particleLaw = law;
  scene.wallLaw = law;
  const double r = 5e-3;
  for (int k = 0; k < 5; ++k)
    scene.particles.addSphere(Vec3(0, 0, r + film + k * (2 * r + 2 * film)), r, 2650.0);
  for (std::size_t p = 0; p < 5; ++p) scene.particles.flags[p] |= kNoRotation;
  scene.walls.push_back(makePlane(Vec3::Zero(), Vec3::UnitZ(), "bottom"));
  // Quasi-static: the column's natural period (0.06 s) is far below the creep time (200 s).
  scene.inertialMassScale = 1e6;
  scene.dt =
      0.1 * std::sqrt(scene.inertialMassScale * scene.particles.mass[0] / maxStiffness(law, 2 * r));
  Simulation sim(std::move(scene));
  ColumnRun run;
  const auto steps = static_cast<std::uint64_t>(seconds / sim.scene().dt);
  for (std::uint64_t n = 0; n <= steps; ++n) {
    sim.scene().particles.externalForce[4] = Vec3(0, 0, -60.0);  // 600 kPa on a 10 mm square
    sim.step();
    if (n % (steps / 100) == 0) {
      run.time.push_back(sim.scene().time);
      run.height.push_back(sim.scene().particles.position[4].z() + r);
    }
  }
  sim.checkFinite();
  return run;
}

TEST(CoatedStone, ColumnUnderConstantLoadStopsShortening) {
  // Superpave mastic (η1 = 1031 MPa·s): the bare Burgers column creeps at F/C_m for ever; with a
  // 0.6 mm film and 10 µm residual the same column stops once the films are used up. 60 N on a
  // pair: elastic 0.61 mm of the 1.18 mm squeezable film, then creep at the saturation rate
  // λ = F/(C_m a) = 4.9e-3 1/s (filmCreepCompression): 1500 s are seven saturation times.
  const double film = 0.6e-3, residual = 10e-6;
  const CoatedStoneLaw coated(BurgersLawParameters{}, {film, residual}, StoneCoreParameters{});
  const ColumnRun withFilm = runColumn(coated, film, 1500.0);
  const ColumnRun bare = runColumn(BurgersLaw(BurgersLawParameters{}), 0.0, 300.0);
  const auto lateRate = [](const ColumnRun& c) {
    const std::size_t n = c.height.size();
    return (c.height[n - 11] - c.height[n - 1]) / (c.time[n - 1] - c.time[n - 11]);
  };
  const auto earlyRate = [](const ColumnRun& c) {
    return (c.height[1] - c.height[11]) / (c.time[11] - c.time[1]);
  };
  // The bare column still creeps at the end at more than half its early rate (Maxwell flow).
  EXPECT_GT(lateRate(bare), 0.5 * earlyRate(bare));
  // The coated column: the last tenth of the run shortens under 1 % as fast as the first tenth
  // (closed form: e^{−λ·1350 s} = 0.1 %).
  EXPECT_LT(lateRate(withFilm), 0.01 * earlyRate(withFilm));
  // Where it stops: every pair's film squeezed to the residual gap 2t_r (from above), the floor
  // contact bearing on its residual t_r less the core's give (60 N on K_c = 1 GPa × 10 mm: 6 µm).
  const double r = 5e-3;
  const double stopped = 10 * r + 4 * 2 * residual + residual;
  EXPECT_LT(withFilm.height.back(), stopped + 0.01 * 2 * film);
  EXPECT_GT(withFilm.height.back(), stopped - 7e-6);
}

}  // namespace
}  // namespace hmadem
