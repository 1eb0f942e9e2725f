#pragma once
// Two-particle verification of the Burgers contact law through the engine's own step (DESIGN.md
// "Protocols: contact verification"; fig. 2.7/2.8 of the founding document). Two spheres, one
// contact, no gravity, no local damping:
//  * relaxation: both spheres fixed at the overlap u0; the force against eq. 2.41;
//  * creep: sphere 0 fixed, sphere 1 pushed by a constant external force F; overlap against F·D(t)
//    (eq. 3.5);
//  * sinusoid: F(t) = P + A sin(2πft) on sphere 1; overlap against the closed form from rest, and
//    in steady state (after 20 Kelvin times and ≥ 1 period, whole periods, creep drift removed by
//    a linear trend, as a dynamic modulus test reads it) |F|/|u| and the lag against |E*| and δ
//    of eq. 3.10–3.16 in contact form.
// With a mastic film (--film-thickness-um) the law is CoatedStoneLaw: creep against its closed form
// filmCreepCompression (the creep saturates at the squeezable film 2(t − t_r)), relaxation at a
// fixed film compression u0 < 2(t − t_r) against eq. 2.41 with C_m/w, w = 1 − u0/(2(t − t_r)).
// The closed forms are quasi-static (massless). Unless a mass is given, the free sphere gets the
// mass that puts the contact's natural frequency sqrt(K_m/m) at 200 times the fastest rate of the
// test (1/τ_k, 1/τ_m, ω), so inertia changes the answer by ~(1/200)² and the run stays short; the
// free sphere starts with the analytic overlap rate so the start excites no oscillation.

#include <optional>
#include <string>
#include <vector>

#include "hmadem/rheology/burgers_model.hpp"

namespace hmadem::verification {

enum class VerificationTest { Relaxation, Creep, Sinusoid };

// What the user asks for (command-line units: SI). Unset values get the defaults of resolve().
struct ContactVerificationRequest {
  VerificationTest test = VerificationTest::Relaxation;
  rheology::BurgersParameters contact;  // K_m, C_m, K_k, C_k in N/m and N·s/m
  std::optional<double> overlap_m;      // relaxation; default 1e-3·radius
  std::optional<double> force_N;        // creep; default K_m·1e-3·radius
  std::optional<double> amplitude_N;    // sinusoid, required
  std::optional<double> frequency_Hz;   // sinusoid, required
  std::optional<double> preload_N;      // sinusoid; default 2 × amplitude (keeps it closed)
  std::optional<double> duration_s;     // default per test (see resolve)
  std::optional<double> dt_s;           // default min(0.5/sqrt(K_m/m), fastest time / 400)
  double radius_m = 1.0;                // R = 1 as fig. 2.7 (the contact form ignores it)
  std::optional<double> mass_kg;        // free sphere; default: quasi-static (see above)
  // With a film (CoatedStoneLaw, creep and relaxation only): t on each sphere, the residual t_r
  // and the stone core stiffness K_c (N/m; default 1000 K_m). The overlap is then the film's
  // compression δ_f = 2R + 2t − distance.
  std::optional<double> filmThickness_m;
  double filmResidual_m = 0.0;
  std::optional<double> coreStiffness_N_per_m;
};

// The request with every default filled in and checked.
struct ContactVerificationSettings {
  VerificationTest test;
  rheology::BurgersParameters contact;
  double overlap_m = 0.0, force_N = 0.0;
  double amplitude_N = 0.0, frequency_Hz = 0.0, preload_N = 0.0;
  double duration_s = 0.0, dt_s = 0.0;
  double radius_m = 1.0, mass_kg = 0.0;
  double stabilityLimit_s = 0.0;  // criticalTimeStep of the contact law for the free sphere
  double steadyStart_s = 0.0;     // sinusoid: start of the steady-state window
  double filmThickness_m = 0.0;   // 0: no film (BurgersLaw)
  double filmResidual_m = 0.0, coreStiffness_N_per_m = 0.0;
  // Creep with a film: whether the stones bear at once (F/K_m + F/K_k ≥ 2(t − t_r)); then the
  // `analytic` column is the bound 2(t − t_r) + F/K_c, not a closed form.
  bool analyticIsBound = false;
  double allowance_m() const { return 2.0 * (filmThickness_m - filmResidual_m); }
};

// Throws InputError (key = the command-line flag) for non-positive parameters, missing sinusoid
// values, a time step above the stability limit, or a run of more than 2e8 steps.
ContactVerificationSettings resolve(const ContactVerificationRequest& request);

struct VerificationSample {
  double time_s, simulated, analytic;  // force (N) for relaxation, overlap (m) otherwise
};

struct ContactVerificationResult {
  std::vector<VerificationSample> samples;  // thinned to a few thousand rows for verify.csv
  double maxRelativeError = 0.0;            // over every step of the run
  std::uint64_t steps = 0;
  // Sinusoid only (steady state): contact-form stiffness modulus |F|/|u| (N/m) and phase (deg).
  double stiffnessSimulated_N_per_m = 0.0, stiffnessAnalytic_N_per_m = 0.0;
  double phaseSimulated_deg = 0.0, phaseAnalytic_deg = 0.0;
};

// Runs the two spheres through hmadem::Simulation::step().
ContactVerificationResult runContactVerification(const ContactVerificationSettings& settings);

const char* testName(VerificationTest test);

}  // namespace hmadem::verification
