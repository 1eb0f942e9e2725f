// Stress relaxation of one Burgers contact held at a fixed overlap: the verification case of the
// founding document (fig. 2.7/2.8, after the PFC2D manual) against eq. 2.41, and the order of
// accuracy of the centered-difference update (eq. 2.28, 2.37). The law is driven alone.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "burgers_drive.hpp"
#include "hmadem/rheology/burgers_model.hpp"

namespace hmadem {
namespace {

// K_k = K_m = 1.2e8 N/m, C_k = C_m = 3e8 N·s/m, two balls of radius 1 (fig. 2.7).
BurgersLaw documentCase() {
  BurgersLawParameters p;
  p.scaleWithRadii = false;
  p.Km_N_per_m = 1.2e8;
  p.Cm_N_s_per_m = 3e8;
  p.Kk_N_per_m = 1.2e8;
  p.Ck_N_s_per_m = 3e8;
  return BurgersLaw(p);
}

// Largest error of the simulated relaxation over [0, duration], relative to the analytic force
// at that time (eq. 2.41 = overlap × relaxation modulus), and the largest absolute error.
struct RelaxationError {
  double relative = 0.0;
  double absolute = 0.0;
};
RelaxationError relaxationError(double dt, double duration) {
  const BurgersLaw law = documentCase();
  const rheology::BurgersParameters e = law.normalElement(2.0);
  test::BurgersDrive drive(law, dt, 2.0);
  const double overlap = 1e-3;  // m; the law is linear, the value only sets the scale
  RelaxationError err;
  const auto steps = static_cast<long>(std::lround(duration / dt));
  for (long n = 0; n <= steps; ++n) {
    const double t = static_cast<double>(n) * dt;
    const double simulated = drive.step(overlap).normal;
    const double analytic = overlap * rheology::relaxationModulus(e, t);
    err.relative = std::max(err.relative, std::abs(simulated - analytic) / analytic);
    err.absolute = std::max(err.absolute, std::abs(simulated - analytic));
  }
  return err;
}

TEST(BurgersRelaxation, DocumentCaseFollowsEq241OverTheWholeRelaxation) {
  // Time constants of this case: 1/z1 ≈ 6.5 s, 1/z2 ≈ 0.96 s. 60 s brings the force down to
  // 0.01 % of its initial value K_m·u0: the whole relaxation, tail included.
  const RelaxationError err = relaxationError(1e-3, 60.0);
  EXPECT_LT(err.relative, 0.005);  // issue 3: within 0.5 % of eq. 2.41
  // The scheme is second order with Δt·z2 ≈ 1e-3: the error is far below the requirement.
  EXPECT_LT(err.relative, 1e-5);
}

TEST(BurgersRelaxation, InitialForceIsMaxwellSpringTimesOverlap) {
  // eq. 2.38–2.40: a new contact has u_k = 0 and all of u0 in the Maxwell spring.
  test::BurgersDrive drive(documentCase(), 1e-3, 2.0);
  const double f0 = drive.step(2e-4).normal;
  EXPECT_NEAR(f0, 1.2e8 * 2e-4, 1e-9 * f0);  // exact up to rounding
  EXPECT_EQ(drive.history.normalKelvin, 0.0);
}

TEST(BurgersRelaxation, SecondOrderInTimeStep) {
  // Halving Δt must divide the error by 4 (trapezoidal rule). Coarse steps so that the
  // truncation error dominates rounding by many orders of magnitude.
  const double e1 = relaxationError(0.2, 30.0).absolute;
  const double e2 = relaxationError(0.1, 30.0).absolute;
  const double e3 = relaxationError(0.05, 30.0).absolute;
  EXPECT_NEAR(e1 / e2, 4.0, 0.3);  // ratio 4 ± 0.3: second order
  EXPECT_NEAR(e2 / e3, 4.0, 0.15);
}

}  // namespace
}  // namespace hmadem
