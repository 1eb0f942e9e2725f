// Parameters of the Burgers law: the continuum → contact conversion of appendix A2 (K = E·D,
// C = η·D with D = R_a + R_b, shear over 2 + 2ν), the wall as a mirror particle (D = 2R), the
// direct contact form, and the rejection of bad input with the key that was wrong.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "hmadem/contact/burgers_law.hpp"
#include "hmadem/core/error.hpp"

namespace hmadem {
namespace {

TEST(BurgersParameters, ContinuumFormScalesWithTheSumOfRadii) {
  BurgersLawParameters p;  // table 3.1 Superpave 150 °C
  const BurgersLaw law(p);
  for (const double d : {2.36e-3, 25e-3}) {
    const BurgersElement e = law.normalElement(d);
    EXPECT_NEAR(e.maxwellStiffness, 19.960e6 * d, 1e-9 * e.maxwellStiffness);
    EXPECT_NEAR(e.maxwellViscosity, 1030.856e6 * d, 1e-9 * e.maxwellViscosity);
    EXPECT_NEAR(e.kelvinStiffness, 19.255e6 * d, 1e-9 * e.kelvinStiffness);
    EXPECT_NEAR(e.kelvinViscosity, 3.717e6 * d, 1e-9 * e.kelvinViscosity);
  }
}

TEST(BurgersParameters, DirectFormIgnoresTheRadii) {
  BurgersLawParameters p;
  p.scaleWithRadii = false;
  p.Km_N_per_m = 1.0e5;
  p.Cm_N_s_per_m = 2.0e5;
  p.Kk_N_per_m = 3.0e5;
  p.Ck_N_s_per_m = 4.0e5;
  const BurgersLaw law(p);
  for (const double d : {1e-3, 2.0}) {
    const BurgersElement e = law.normalElement(d);
    EXPECT_EQ(e.maxwellStiffness, 1.0e5);
    EXPECT_EQ(e.maxwellViscosity, 2.0e5);
    EXPECT_EQ(e.kelvinStiffness, 3.0e5);
    EXPECT_EQ(e.kelvinViscosity, 4.0e5);
    EXPECT_NEAR(law.shearElement(d).maxwellStiffness, 1.0e5 / 2.7, 1e-6);  // ν = 0.35
  }
}

// A wall acts as a mirror particle: the engine passes sumRadii = 2R for a sphere of radius R on
// a wall, so the wall contact is the contact of two equal spheres of radius R.
TEST(BurgersParameters, WallContactEqualsContactWithMirrorParticle) {
  const BurgersLaw law{BurgersLawParameters{}};
  const double r = 5e-3, dt = 1e-5;
  ContactGeometry wall{Vec3::UnitZ(), 1e-6, Vec3(1e-3, 0.0, -2e-3), 2.0 * r, r, 1e-3};
  ContactGeometry pair = wall;
  pair.effectiveRadius = 0.5 * r;  // R·R/(R + R)
  ContactHistory hw, hp;
  for (int n = 0; n < 100; ++n) {
    wall.overlap = pair.overlap = 1e-6 + 2e-9 * n;
    const ContactForce fw = law.force(wall, hw, dt), fp = law.force(pair, hp, dt);
    ASSERT_EQ(fw.normal, fp.normal);
    ASSERT_EQ(fw.tangential, fp.tangential);
  }
  EXPECT_NEAR(law.normalElement(2.0 * r).maxwellStiffness, 19.960e6 * 2.0 * r, 1e-6);
}

std::string rejectedKey(const BurgersLawParameters& p) {
  try {
    BurgersLaw law(p);
  } catch (const InputError& e) {
    return e.context().key;
  }
  return "";
}

TEST(BurgersParameters, BadValuesAreInputErrorsNamingTheKey) {
  BurgersLawParameters p;
  p.E1_MPa = 0.0;
  EXPECT_EQ(rejectedKey(p), "E1_MPa");
  p = {};
  p.eta2_MPa_s = -1.0;
  EXPECT_EQ(rejectedKey(p), "eta2_MPa_s");
  p = {};
  p.poisson = 0.5;
  EXPECT_EQ(rejectedKey(p), "poisson");
  p = {};
  p.friction_angle_deg = 90.0;
  EXPECT_EQ(rejectedKey(p), "friction_angle_deg");
  p = {};
  p.scaleWithRadii = false;
  p.Ck_N_s_per_m = 0.0;
  EXPECT_EQ(rejectedKey(p), "Ck_N_s_per_m");
  p.Ck_N_s_per_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rejectedKey(p), "Ck_N_s_per_m");
  p = {};
  p.scaleWithRadii = false;
  p.E1_MPa = -5.0;  // the continuum form is not used: not checked
  EXPECT_EQ(rejectedKey(p), "");
}

TEST(BurgersParameters, FrictionDefaultIsHalf) {
  // Assumption (not stated by the document): tan φ = 0.5.
  EXPECT_NEAR(BurgersLaw(BurgersLawParameters{}).frictionCoefficient(), 0.5, 1e-12);
}

}  // namespace
}  // namespace hmadem
