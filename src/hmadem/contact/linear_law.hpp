#pragma once
// Linear spring–dashpot contact with Coulomb friction and a tangential spring carried with the
// contact frame (Cundall & Strack 1979; the "hooke/history" model of LIGGGHTS).

#include <cmath>
#include <limits>

#include "hmadem/contact/contact_geometry.hpp"

namespace hmadem {

struct LinearLawParameters {
  double normalStiffness_N_per_m = 1.5e4;  // k_n
  double tangentialStiffnessRatio =
      2.0 / 7.0;             // k_t / k_n (2/7: equal normal and tangential periods)
  double restitution = 0.5;  // e_n in (0, 1]; sets the normal dashpot
  double friction = 0.5;     // Coulomb coefficient μ = tan φ
  // No attraction: the dashpot may not pull a separating pair together. With false the force
  // follows the linear oscillator exactly (the closed forms of restitution and duration).
  bool noTension = true;
};

class LinearLaw {
 public:
  LinearLaw() : LinearLaw(LinearLawParameters{}) {}
  explicit LinearLaw(const LinearLawParameters& p)
      : kn_(p.normalStiffness_N_per_m),
        kt_(p.normalStiffness_N_per_m * p.tangentialStiffnessRatio),
        friction_(p.friction),
        dampingRatio_(dampingRatioOf(p.restitution)),
        noTension_(p.noTension) {}

  // Damping ratio ζ of the normal dashpot giving restitution e for a linear oscillator:
  // e = exp(−ζπ/√(1−ζ²))  ⇒  ζ = −ln e / √(π² + ln² e).
  static double dampingRatioOf(double restitution) {
    const double l = std::log(restitution);
    return -l / std::sqrt(kPi * kPi + l * l);
  }

  double normalStiffness() const { return kn_; }
  double tangentialStiffness() const { return kt_; }
  double dampingRatio() const { return dampingRatio_; }
  double friction() const { return friction_; }
  // Stiffness a time step must resolve, for a contact of the given radii sum.
  double maxStiffness(double /*sumRadii*/) const { return kn_; }
  double filmThickness() const { return 0.0; }  // bare particles

  // The per-sweep state the kernels hand to force() (see BurgersLaw::step): here just Δt.
  double step(double dt) const { return dt; }
  ContactForce force(const ContactGeometry& g, ContactHistory& h, double dt) const {
    const double cn = 2.0 * dampingRatio_ * std::sqrt(g.effectiveMass * kn_);
    const double normalSpeed = g.relativeVelocity.dot(g.normal);  // < 0 when approaching
    ContactForce f;
    f.normal = kn_ * g.overlap - cn * normalSpeed;
    if (noTension_) f.normal = std::max(0.0, f.normal);

    const Vec3 tangentialVelocity = g.relativeVelocity - normalSpeed * g.normal;
    if (h.active == 0) h.shearForce.setZero();
    rotateIntoTangentPlane(h.shearForce, g.normal);
    h.shearForce -= kt_ * dt * tangentialVelocity;
    const double cap = friction_ * std::max(0.0, f.normal);
    // Slip when |F_s| > cap. A sticking contact well below the cap is told without the root: the
    // margin of 4ε covers the rounding of cap² and of the root, so the decision, and every bit of
    // the result, is the one the root gives (the root's latency was the loop's largest stall).
    const double magnitude2 = h.shearForce.squaredNorm();
    h.flags &= ~1u;
    if (magnitude2 >= cap * cap * (1.0 - 4.0 * std::numeric_limits<double>::epsilon())) {
      const double magnitude = std::sqrt(magnitude2);
      if (magnitude > cap) {
        h.shearForce *= cap / magnitude;
        h.flags |= 1u;  // sliding
      }
    }
    f.tangential = h.shearForce;
    h.normalForce = f.normal;
    h.overlap = g.overlap;
    h.active = 1;
    return f;
  }

 private:
  double kn_, kt_, friction_, dampingRatio_;
  bool noTension_;
};

}  // namespace hmadem
