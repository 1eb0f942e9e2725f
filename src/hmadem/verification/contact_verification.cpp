#include "hmadem/verification/contact_verification.hpp"

#include <fmt/core.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "hmadem/contact/burgers_law.hpp"
#include "hmadem/contact/coated_stone_law.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/engine/simulation.hpp"
#include "hmadem/verification/burgers_load_response.hpp"

namespace hmadem::verification {
namespace {

constexpr double kStiffnessToRate = 200.0;  // sqrt(K_m/m) / fastest rate of the test
constexpr double kStepsPerFastestTime = 400.0;
constexpr double kMaxSteps = 2e8;
constexpr std::size_t kCsvRows = 5000;

void requirePositive(const std::optional<double>& value, const char* flag) {
  if (value && !(*value > 0.0 && std::isfinite(*value)))
    throw InputError({"", flag, std::nullopt, "> 0"}, fmt::format("value is {:g}", *value));
}

// The element in the direct contact form (N/m, N·s/m), whatever the particles' radii.
BurgersLawParameters directParameters(const rheology::BurgersParameters& c) {
  BurgersLawParameters p;
  p.scaleWithRadii = false;
  p.Km_N_per_m = c.maxwellStiffness;
  p.Cm_N_s_per_m = c.maxwellViscosity;
  p.Kk_N_per_m = c.kelvinStiffness;
  p.Ck_N_s_per_m = c.kelvinViscosity;
  return p;
}

BurgersLaw lawOf(const rheology::BurgersParameters& c) {
  return BurgersLaw(directParameters(c));
}

ContactModel modelOf(const ContactVerificationSettings& s) {
  if (s.filmThickness_m <= 0.0) return lawOf(s.contact);
  StoneCoreParameters core;
  core.stiffness_N_per_m = s.coreStiffness_N_per_m;
  return CoatedStoneLaw(directParameters(s.contact), {s.filmThickness_m, s.filmResidual_m}, core);
}

// The relaxation element with the film's dashpot fluidity at a fixed compression u0.
rheology::BurgersParameters filmRelaxationElement(const ContactVerificationSettings& s) {
  rheology::BurgersParameters c = s.contact;
  c.maxwellViscosity /= 1.0 - s.overlap_m / s.allowance_m();
  return c;
}

// Slower root of a2 s² + a1 s + 1 = 0 (eq. 2.41): the time scale of the relaxation's tail.
double slowRelaxationRate(const rheology::BurgersParameters& c) {
  const rheology::BurgersOperator op = rheology::burgersOperator(c);
  return (op.p1 - std::sqrt(op.p1 * op.p1 - 4.0 * op.p2)) / (2.0 * op.p2);
}

}  // namespace

const char* testName(VerificationTest test) {
  switch (test) {
    case VerificationTest::Relaxation:
      return "relaxation";
    case VerificationTest::Creep:
      return "creep";
    case VerificationTest::Sinusoid:
      return "sinusoid";
  }
  return "";
}

ContactVerificationSettings resolve(const ContactVerificationRequest& r) {
  requirePositive(r.contact.maxwellStiffness, "--Km");
  requirePositive(r.contact.maxwellViscosity, "--Cm");
  requirePositive(r.contact.kelvinStiffness, "--Kk");
  requirePositive(r.contact.kelvinViscosity, "--Ck");
  requirePositive(r.radius_m, "--radius");
  for (const auto& [value, flag] : {std::pair{r.overlap_m, "--overlap"},
                                    {r.force_N, "--force"},
                                    {r.amplitude_N, "--amplitude"},
                                    {r.frequency_Hz, "--frequency"},
                                    {r.duration_s, "--duration"},
                                    {r.dt_s, "--dt"},
                                    {r.mass_kg, "--mass"}})
    requirePositive(value, flag);
  if (r.preload_N && !(*r.preload_N >= 0.0 && std::isfinite(*r.preload_N)))
    throw InputError({"", "--preload", std::nullopt, ">= 0"}, "negative preload");

  ContactVerificationSettings s;
  s.test = r.test;
  s.contact = r.contact;
  s.radius_m = r.radius_m;
  const auto& c = r.contact;
  const double km = c.maxwellStiffness;
  const double tauKelvin = c.kelvinViscosity / c.kelvinStiffness;
  const double tauMaxwell = c.maxwellViscosity / km;
  double fastest = std::min(tauKelvin, tauMaxwell);  // shortest time scale of the test (s)
  const bool sinusoid = r.test == VerificationTest::Sinusoid;
  if (sinusoid) {
    if (!r.amplitude_N || !r.frequency_Hz)
      throw InputError({"", r.amplitude_N ? "--frequency" : "--amplitude", std::nullopt,
                        "--amplitude N --frequency HZ"},
                       "the sinusoid test needs an amplitude and a frequency");
    s.amplitude_N = *r.amplitude_N;
    s.frequency_Hz = *r.frequency_Hz;
    s.preload_N = r.preload_N.value_or(2.0 * s.amplitude_N);
    if (s.preload_N <= s.amplitude_N)
      throw InputError({"", "--preload", std::nullopt, fmt::format("> {:g} N", s.amplitude_N)},
                       "the preload must exceed the amplitude to keep the contact closed");
    fastest = std::min(fastest, 1.0 / (2.0 * kPi * s.frequency_Hz));
  }
  s.overlap_m = r.overlap_m.value_or(1e-3 * s.radius_m);
  s.force_N = r.force_N.value_or(km * 1e-3 * s.radius_m);
  if (r.filmThickness_m) {
    requirePositive(r.filmThickness_m, "--film-thickness-um");
    if (sinusoid)
      throw InputError({"", "--film-thickness-um", std::nullopt, "--test creep or relaxation"},
                       "the film has no closed form under a sinusoidal force");
    if (!(r.filmResidual_m >= 0.0 && r.filmResidual_m < *r.filmThickness_m))
      throw InputError({"", "--film-residual-um", std::nullopt, "0 <= residual < thickness"},
                       fmt::format("residual {:g} m", r.filmResidual_m));
    requirePositive(r.coreStiffness_N_per_m, "--core-stiffness");
    s.filmThickness_m = *r.filmThickness_m;
    s.filmResidual_m = r.filmResidual_m;
    s.coreStiffness_N_per_m = r.coreStiffness_N_per_m.value_or(1000.0 * km);
    if (r.test == VerificationTest::Relaxation && !(s.overlap_m < s.allowance_m()))
      throw InputError({"", "--overlap", std::nullopt,
                        fmt::format("< {:g} m, the squeezable film 2(t - t_r)", s.allowance_m())},
                       "relaxation with the film is verified while the stones do not bear");
    s.analyticIsBound = r.test == VerificationTest::Creep &&
                        s.force_N / km + s.force_N / c.kelvinStiffness >= s.allowance_m();
  }
  if (s.overlap_m >= s.radius_m)
    throw InputError({"", "--overlap", std::nullopt, fmt::format("< {:g} m", s.radius_m)},
                     "overlap larger than the radius");

  // Quasi-static free sphere (see the header) unless the user gave its mass.
  const double naturalRate = kStiffnessToRate / fastest;
  s.mass_kg = r.mass_kg.value_or(km / (naturalRate * naturalRate));
  const ContactModel law = modelOf(s);
  const double stiffest = maxStiffness(law, 2.0 * s.radius_m);
  s.stabilityLimit_s =
      s.filmThickness_m > 0.0
          ? std::get<CoatedStoneLaw>(law).criticalTimeStep(s.mass_kg, 2.0 * s.radius_m)
          : std::get<BurgersLaw>(law).criticalTimeStep(s.mass_kg, 2.0 * s.radius_m);
  s.dt_s = r.dt_s.value_or(
      std::min(0.5 * std::sqrt(s.mass_kg / stiffest), fastest / kStepsPerFastestTime));
  if (s.dt_s > s.stabilityLimit_s)
    throw InputError({"", "--dt", std::nullopt,
                      fmt::format("<= {:.4g} s, the stability limit of the explicit scheme for a "
                                  "{:.4g} kg sphere on this contact",
                                  s.stabilityLimit_s, s.mass_kg)},
                     fmt::format("time step {:g} s is unstable", s.dt_s));

  const double period = sinusoid ? 1.0 / s.frequency_Hz : 0.0;
  if (sinusoid) {
    // Force control: transients decay with the Kelvin time only (the Maxwell dashpot drifts).
    // The start excites no mass–spring oscillation (the free sphere starts at the analytic
    // rate), so one period or 20 Kelvin times, whichever is longer, in whole periods.
    s.steadyStart_s = period * std::max(1.0, std::ceil(20.0 * tauKelvin / period));
  }
  double defaultDuration = 0.0;
  switch (r.test) {
    case VerificationTest::Relaxation:
      defaultDuration = 6.0 / slowRelaxationRate(c);
      break;
    case VerificationTest::Creep:
      defaultDuration = std::max(10.0 * tauKelvin, tauMaxwell);
      // With a film: five saturation times C_m·a/F as well, to see the creep stop.
      if (s.filmThickness_m > 0.0)
        defaultDuration =
            std::max(defaultDuration, 5.0 * c.maxwellViscosity * s.allowance_m() / s.force_N);
      break;
    case VerificationTest::Sinusoid:
      defaultDuration = s.steadyStart_s + 2.0 * period;
      break;
  }
  s.duration_s = r.duration_s.value_or(defaultDuration);
  if (sinusoid && s.duration_s < s.steadyStart_s + period)
    throw InputError({"", "--duration", std::nullopt,
                      fmt::format(">= {:g} s (the transient, 20 Kelvin times or one period, then "
                                  "one whole period)",
                                  s.steadyStart_s + period)},
                     "too short for a steady state");
  if (s.duration_s / s.dt_s > kMaxSteps)
    throw InputError(
        {"", "--dt", std::nullopt,
         fmt::format(">= {:g} s (at most {:g} steps)", s.duration_s / kMaxSteps, kMaxSteps)},
        fmt::format("{:g} steps are too many", s.duration_s / s.dt_s));
  return s;
}

ContactVerificationResult runContactVerification(const ContactVerificationSettings& s) {
  const rheology::BurgersParameters& c = s.contact;
  const double omega = 2.0 * kPi * s.frequency_Hz;
  const bool relaxation = s.test == VerificationTest::Relaxation;
  const bool sinusoid = s.test == VerificationTest::Sinusoid;

  // Sphere 0 at the origin, fixed; sphere 1 above it at the initial overlap of the test.
  const double u0 =
      relaxation ? s.overlap_m : (sinusoid ? s.preload_N : s.force_N) / c.maxwellStiffness;
  const double volume = 4.0 / 3.0 * kPi * std::pow(s.radius_m, 3);
  Scene scene;
  scene.gravity = Vec3::Zero();
  scene.localDamping = 0.0;
  scene.dt = s.dt_s;
  scene.particleLaw = modelOf(s);
  scene.wallLaw = modelOf(s);
  const double reach = 2.0 * (s.radius_m + s.filmThickness_m);  // distance of first touch
  Particles& p = scene.particles;
  p.addSphere(Vec3::Zero(), s.radius_m, s.mass_kg / volume);
  p.addSphere(Vec3(0.0, 0.0, reach - u0), s.radius_m, s.mass_kg / volume);
  p.flags[0] |= kFixed | kNoRotation;
  p.flags[1] |= kNoRotation;
  if (relaxation) p.flags[1] |= kFixed;
  // Start on the analytic trajectory: the free sphere moves in at the initial overlap rate.
  const bool film = s.filmThickness_m > 0.0;
  // The film's dashpot starts at fluidity 1 − u0/a (a = 2(t − t_r)).
  const double fluidity0 = film ? std::max(0.0, 1.0 - u0 / s.allowance_m()) : 1.0;
  if (s.test == VerificationTest::Creep)
    p.velocity[1].z() = -s.force_N * (fluidity0 / c.maxwellViscosity + 1.0 / c.kelvinViscosity);
  if (sinusoid)
    p.velocity[1].z() = -sinusoidOverlapRateAtStart(c, s.preload_N, s.amplitude_N, omega);

  Simulation sim(std::move(scene));
  const auto steps = static_cast<std::uint64_t>(std::llround(s.duration_s / s.dt_s));
  const std::uint64_t stride = std::max<std::uint64_t>(1, steps / kCsvRows);
  ContactVerificationResult result;
  result.steps = steps;
  // Steady-state fit u ≈ c0 + c1 t + a sin ωt + b cos ωt over whole periods, by normal equations.
  const double period = sinusoid ? 1.0 / s.frequency_Hz : 0.0;
  const double windowStart =
      sinusoid ? s.duration_s - period * std::floor((s.duration_s - s.steadyStart_s) / period)
               : 0.0;
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  double windowOverlap = 0.0;
  for (std::uint64_t n = 0; n <= steps; ++n) {
    const double t = sim.scene().time;
    const Particles& q = sim.scene().particles;
    const double overlap = reach - (q.position[1] - q.position[0]).norm();
    if (s.test == VerificationTest::Creep) sim.scene().particles.externalForce[1].z() = -s.force_N;
    if (sinusoid)
      sim.scene().particles.externalForce[1].z() =
          -(s.preload_N + s.amplitude_N * std::sin(omega * t));
    sim.step();
    if (n % 4096 == 0) sim.checkFinite();
    double simulated = overlap, analytic = 0.0;
    switch (s.test) {
      case VerificationTest::Relaxation:
        // The pair force is the only force on particle 0 (no walls): its sum, on any thread count.
        simulated = sim.scene().particles.force[0].norm();
        analytic = relaxationForce(film ? filmRelaxationElement(s) : c, s.overlap_m, t);
        break;
      case VerificationTest::Creep:
        analytic = !film               ? creepOverlap(c, s.force_N, t)
                   : s.analyticIsBound ? s.allowance_m() + s.force_N / s.coreStiffness_N_per_m
                                       : filmCreepCompression(c, s.force_N, s.allowance_m(), t);
        break;
      case VerificationTest::Sinusoid:
        analytic = sinusoidOverlap(c, s.preload_N, s.amplitude_N, omega, t);
        break;
    }
    result.maxRelativeError =
        std::max(result.maxRelativeError, std::abs(simulated - analytic) / std::abs(analytic));
    if (n % stride == 0 || n == steps) result.samples.push_back({t, simulated, analytic});
    if (sinusoid && t >= windowStart - 0.5 * s.dt_s) {
      // Trend in window-relative time in [0, 1) and overlap relative to the window's first
      // value: the normal equations stay well conditioned at 0.01 Hz too.
      if (rhs.isZero() && normal.isZero()) windowOverlap = overlap;
      const double x = (t - windowStart) / (s.duration_s - windowStart);
      const Eigen::Vector4d row(1.0, x, std::sin(omega * t), std::cos(omega * t));
      normal += row * row.transpose();
      rhs += row * (overlap - windowOverlap);
    }
  }
  if (sinusoid) {
    const Eigen::Vector4d fit = normal.ldlt().solve(rhs);
    // u = U cos δ sin ωt − U sin δ cos ωt (the overlap lags the force by δ).
    result.stiffnessSimulated_N_per_m = s.amplitude_N / std::hypot(fit(2), fit(3));
    result.phaseSimulated_deg = std::atan2(-fit(3), fit(2)) * 180.0 / kPi;
    result.stiffnessAnalytic_N_per_m = rheology::dynamicModulus(c, omega);
    result.phaseAnalytic_deg = rheology::phaseAngle(c, omega) * 180.0 / kPi;
  }
  return result;
}

}  // namespace hmadem::verification
