// The Burgers law through the engine's own step: two real particles (hmadem::Simulation) in
// relaxation, creep and sinusoidal loading against the closed forms (eq. 2.41, 3.5, 3.10–3.16),
// the protocol behind `hmadem verify-contact`.

#include <gtest/gtest.h>

#include <cmath>

#include "hmadem/contact/burgers_law.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/verification/burgers_load_response.hpp"
#include "hmadem/verification/contact_verification.hpp"

namespace hmadem::verification {
namespace {

// K_k = K_m = 1.2e8 N/m, C_k = C_m = 3e8 N·s/m, R = 1 (fig. 2.7).
const rheology::BurgersParameters kDocumentCase{1.2e8, 3e8, 1.2e8, 3e8};

// Table 3.1 Superpave mastic at 150 °C in contact form for two 2.36 mm aggregates
// (K = E·D, C = η·D, D = R_a + R_b = 2.36 mm).
rheology::BurgersParameters superpave150() {
  return BurgersLaw(BurgersLawParameters{}).normalElement(2.36e-3);
}

ContactVerificationResult run(ContactVerificationRequest r) {
  return runContactVerification(resolve(r));
}

TEST(ContactVerification, RelaxationOfTheDocumentCaseThroughTheEngine) {
  ContactVerificationRequest r;
  r.test = VerificationTest::Relaxation;
  r.contact = kDocumentCase;
  const ContactVerificationResult out = run(r);
  EXPECT_LT(out.maxRelativeError, 0.005);  // issue 3: within 0.5 % of eq. 2.41, whole relaxation
  ASSERT_GT(out.samples.size(), 100u);
  // The default run covers the whole relaxation: the last force is e^{−6} of the slow mode.
  EXPECT_LT(out.samples.back().analytic, 0.01 * out.samples.front().analytic);
}

TEST(ContactVerification, RelaxationIsSecondOrderInTimeStepThroughTheEngine) {
  ContactVerificationRequest r;
  r.test = VerificationTest::Relaxation;
  r.contact = kDocumentCase;
  r.duration_s = 20.0;
  r.dt_s = 0.2;
  r.mass_kg = 1e8;  // fixed particles: the mass only enters the stability check
  const double e1 = run(r).maxRelativeError;
  r.dt_s = 0.1;
  const double e2 = run(r).maxRelativeError;
  EXPECT_NEAR(e1 / e2, 4.0, 0.3);  // halving Δt divides the error by 4 ± 0.3
}

TEST(ContactVerification, CreepThroughTheEngine) {
  for (const auto& contact : {kDocumentCase, superpave150()}) {
    ContactVerificationRequest r;
    r.test = VerificationTest::Creep;
    r.contact = contact;
    r.radius_m = contact.maxwellStiffness > 1e6 ? 1.0 : 1.18e-3;
    const ContactVerificationResult out = run(r);
    EXPECT_LT(out.maxRelativeError, 0.005);  // issue 3: within 0.5 % of eq. 3.5
  }
}

TEST(ContactVerification, SinusoidSteadyStateMatchesEq316From001To25Hz) {
  const rheology::BurgersParameters c = superpave150();
  for (const double f : {0.01, 0.1, 0.2, 0.5, 1.0, 2.5, 10.0, 20.0, 25.0}) {
    ContactVerificationRequest r;
    r.test = VerificationTest::Sinusoid;
    r.contact = c;
    r.radius_m = 1.18e-3;
    r.amplitude_N = 0.01;  // preload 0.02 N: overlaps of a few tenths of a µm
    r.frequency_Hz = f;
    const ContactVerificationResult out = run(r);
    SCOPED_TRACE(f);
    // issue 3: within 1 % of |E*| and 0.5° of the phase angle.
    EXPECT_NEAR(out.stiffnessSimulated_N_per_m / out.stiffnessAnalytic_N_per_m, 1.0, 0.01);
    EXPECT_NEAR(out.phaseSimulated_deg, out.phaseAnalytic_deg, 0.5);
    EXPECT_LT(out.maxRelativeError, 0.005);  // the whole history, transient included
  }
}

TEST(ContactVerification, SinusoidClosedFormTendsToTheDynamicModulus) {
  // The closed form from rest becomes P·D(t) + |D*|·A·sin(ωt − δ) plus a constant (eq. 3.10–3.13).
  const rheology::BurgersParameters c = superpave150();
  const double omega = 2.0 * kPi * 2.5, a = 0.01;
  const double t0 = 50.0, quarter = 0.25 * 2.0 * kPi / omega;
  // Long after the start, at ωt = 2πk the periodic part is A/(ωC_m) − A·D'' and a quarter
  // period later A/(ωC_m) + A·D' (D' = |D*| cos δ, D'' = |D*| sin δ of eq. 3.11–3.13).
  const auto periodic = [&](double t) { return sinusoidOverlap(c, 0.0, a, omega, t); };
  const double k = std::ceil(t0 * omega / (2.0 * kPi));
  const double t1 = 2.0 * kPi * k / omega;
  const double sinPart = periodic(t1 + quarter) - periodic(t1);
  const double mean = a / (omega * c.maxwellViscosity);  // the Maxwell dashpot's offset
  const double dStar = 1.0 / rheology::dynamicModulus(c, omega);
  const double delta = rheology::phaseAngle(c, omega);
  EXPECT_NEAR(periodic(t1), mean - dStar * a * std::sin(delta), 1e-9 * dStar * a);
  EXPECT_NEAR(sinPart, dStar * a * (std::cos(delta) + std::sin(delta)), 1e-9 * dStar * a);
}

std::string rejectedFlag(const ContactVerificationRequest& r) {
  try {
    resolve(r);
  } catch (const InputError& e) {
    return e.context().key;
  }
  return "";
}

TEST(ContactVerification, BadParametersAreInputErrors) {
  ContactVerificationRequest r;
  r.contact = kDocumentCase;
  EXPECT_EQ(rejectedFlag(r), "");
  r.contact.kelvinViscosity = 0.0;
  EXPECT_EQ(rejectedFlag(r), "--Ck");
  r.contact = kDocumentCase;
  r.contact.maxwellStiffness = -1.0;
  EXPECT_EQ(rejectedFlag(r), "--Km");
  r.contact = kDocumentCase;
  r.mass_kg = 1.0;
  r.dt_s = 1.01 * 2.0 * std::sqrt(1.0 / 1.2e8);  // above the normal-mode limit 2·sqrt(m/K_m)
  EXPECT_EQ(rejectedFlag(r), "--dt");
  r.dt_s.reset();
  r.test = VerificationTest::Sinusoid;
  EXPECT_EQ(rejectedFlag(r), "--amplitude");
  r.amplitude_N = 1.0;
  EXPECT_EQ(rejectedFlag(r), "--frequency");
  r.frequency_Hz = 1.0;
  r.preload_N = 0.5;  // below the amplitude: the contact would open
  EXPECT_EQ(rejectedFlag(r), "--preload");
}

}  // namespace
}  // namespace hmadem::verification
