// Stability limit of the explicit engine step with the Burgers law: Δt_c = 2·sqrt(m/K_m)
// (burgers_law.hpp explains why). Checked two independent ways: the spectral radius of one step
// measured by applying the law as a black box to the basis states, and a direct leapfrog
// integration of a mass pressed on the contact just below and just above the limit.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "hmadem/contact/burgers_law.hpp"

namespace hmadem {
namespace {

BurgersLaw directLaw(double km, double cm, double kk, double ck) {
  BurgersLawParameters p;
  p.scaleWithRadii = false;
  p.Km_N_per_m = km;
  p.Cm_N_s_per_m = cm;
  p.Kk_N_per_m = kk;
  p.Ck_N_s_per_m = ck;
  p.allowTension = true;  // the linear analysis needs the law linear
  return BurgersLaw(p);
}

// One engine step (law, then leapfrog) on the state (overlap rate w, force f, Kelvin u_k).
Eigen::Vector3d engineStep(const BurgersLaw& law, double m, double dt, const Eigen::Vector3d& x) {
  const double reference = 1.0;  // any positive overlap: the law only sees increments
  ContactHistory h;
  h.active = 1;
  h.overlap = reference;
  h.normalForce = x(1);
  h.normalKelvin = x(2);
  ContactGeometry g{Vec3::UnitZ(), reference + x(0) * dt, Vec3::Zero(), 2.0, 0.5, m};
  const double f = law.force(g, h, dt).normal;
  return {x(0) - f / m * dt, f, h.normalKelvin};
}

double spectralRadius(const BurgersLaw& law, double m, double dt) {
  const double km = law.normalElement(2.0).maxwellStiffness;
  const Eigen::Vector3d scale(1.0, km * dt, dt);  // balanced columns
  Eigen::Matrix3d step;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e(j) = scale(j);
    step.col(j) = engineStep(law, m, dt, e).cwiseQuotient(scale);
  }
  return step.eigenvalues().cwiseAbs().maxCoeff();
}

struct Case {
  double km, cm, kk, ck, mass;
};
const std::vector<Case> kCases = {
    {1.2e8, 3e8, 1.2e8, 3e8, 1.0},              // fig. 2.7, heavy ball
    {1.2e8, 3e8, 1.2e8, 3e8, 1e-5},             // fig. 2.7, light ball
    {4.71e4, 2.43e6, 4.54e4, 8.77e3, 9.12e-6},  // table 3.1 Superpave 150 °C, 2.36 mm pair
    {1e5, 1e1, 1e6, 1e0, 1e-3},                 // dashpots dominant: strongly damped
};

TEST(BurgersStability, SpectralRadiusCrossesOneAtTheStatedLimit) {
  for (const Case& c : kCases) {
    const BurgersLaw law = directLaw(c.km, c.cm, c.kk, c.ck);
    const double dtc = burgersCriticalTimeStep(law.normalElement(2.0), c.mass);
    EXPECT_DOUBLE_EQ(dtc, 2.0 * std::sqrt(c.mass / c.km));
    SCOPED_TRACE(c.mass);
    // ±1 % around the limit: stable below (radius ≤ 1 up to rounding), unstable above.
    EXPECT_LE(spectralRadius(law, c.mass, 0.99 * dtc), 1.0 + 1e-9);
    EXPECT_GT(spectralRadius(law, c.mass, 1.01 * dtc), 1.0 + 1e-3);
    // And over a range of smaller steps (no earlier crossing by a complex pair).
    for (double r = 0.05; r < 0.99; r += 0.05)
      EXPECT_LE(spectralRadius(law, c.mass, r * dtc), 1.0 + 1e-9) << r;
  }
}

// A mass m pressed by F on the contact, released 1e-10 away from equilibrium (small, so that a
// growing mode takes long to open the contact): deviation of the contact force from F at each
// step, relative to the initial deviation.
std::vector<double> deviations(const BurgersLaw& law, double m, double dt, int steps) {
  const double km = law.normalElement(2.0).maxwellStiffness;
  const double press = 1.0;  // N
  const double start = 1e-10;
  double u = (1.0 + start) * press / km, w = 0.0;
  std::vector<double> out;
  ContactHistory h;
  ContactGeometry g{Vec3::UnitZ(), u, Vec3::Zero(), 2.0, 0.5, m};
  for (int n = 0; n < steps; ++n) {
    g.overlap = u;
    const double f = law.force(g, h, dt).normal;
    out.push_back(std::abs(f - press) / (start * press));
    w += (press - f) / m * dt;  // leapfrog on the overlap: pressed together by `press`
    u += w * dt;
  }
  return out;
}
double largest(const std::vector<double>& v, std::size_t from, std::size_t to) {
  return *std::max_element(v.begin() + static_cast<long>(from), v.begin() + static_cast<long>(to));
}

TEST(BurgersStability, DirectIntegrationStaysBoundedBelowAndDivergesAbove) {
  for (const Case& c : kCases) {
    const BurgersLaw law = directLaw(c.km, c.cm, c.kk, c.ck);
    const double dtc = burgersCriticalTimeStep(law.normalElement(2.0), c.mass);
    SCOPED_TRACE(c.mass);
    // 2 % below: the last 10000 steps never exceed the first 10000 (no growth; rounding aside).
    const std::vector<double> below = deviations(law, c.mass, 0.98 * dtc, 20000);
    EXPECT_LE(largest(below, 10000, 20000), largest(below, 0, 10000) * (1.0 + 1e-9));
    // 2 % above: the step-flipping mode grows, by |λ| ≈ 1.5 a step for a pure spring and by
    // about 1 % a step in the strongly damped case: a factor 1e3 within 3000 steps.
    const std::vector<double> above = deviations(law, c.mass, 1.02 * dtc, 3000);
    EXPECT_GT(largest(above, 0, 3000), 1e3);
  }
}

TEST(BurgersStability, LawLimitIsTheStricterOfNormalAndTangentialModes) {
  BurgersLawParameters p;  // continuum form, ν = 0.35
  const BurgersLaw law(p);
  const double sumRadii = 2.36e-3, m = 1e-5;
  const double normal = burgersCriticalTimeStep(law.normalElement(sumRadii), m);
  const double shear = burgersCriticalTimeStep(law.shearElement(sumRadii), m * 2.0 / 7.0);
  // With ν = 0.35, K_s = K_m/2.7 on 2/7 of the mass: 3.5/2.7 > 1, the tangential mode is stricter.
  EXPECT_LT(shear, normal);
  EXPECT_DOUBLE_EQ(law.criticalTimeStep(m, sumRadii), shear);
  EXPECT_NEAR(law.criticalTimeStep(m, sumRadii), 2.0 * std::sqrt(m / law.maxStiffness(sumRadii)),
              1e-12 * shear);  // maxStiffness is the stiffness of the same limit
}

}  // namespace
}  // namespace hmadem
