#pragma once
// Closed-form responses of one Burgers element (contact form: K in N/m, C in N·s/m) to the three
// load histories of the two-particle verification, all starting from rest at t = 0 (eq. 2.38–2.40:
// the first load sits in the Maxwell spring). Oracles of `hmadem verify-contact` and its tests.

#include <cmath>

#include "hmadem/rheology/burgers_model.hpp"

namespace hmadem::verification {

// Relaxation: force at a fixed overlap u0 (eq. 2.41 = u0·E(t), eq. 3.9 in contact form).
inline double relaxationForce(const rheology::BurgersParameters& p, double overlap, double t) {
  return overlap * rheology::relaxationModulus(p, t);
}

// Creep: overlap under a fixed force F (eq. 3.5 in contact form).
inline double creepOverlap(const rheology::BurgersParameters& p, double force, double t) {
  return force * rheology::creepCompliance(p, t);
}

// Overlap under F(t) = P + A·sin(ωt) applied at t = 0 (Boltzmann superposition of eq. 3.5):
//   u(t) = P·D(t) + A·ω ∫0^t D(t − s) cos(ωs) ds
// with D = 1/K_m + t/C_m + (1 − e^{−t/τ})/K_k, τ = C_k/K_k, integrated in closed form. For large t
// the periodic part tends to |D*|·A·sin(ωt − δ) of eq. 3.10–3.13, the rest to the creep drift.
inline double sinusoidOverlap(const rheology::BurgersParameters& p, double preload,
                              double amplitude, double omega, double t) {
  const double km = p.maxwellStiffness, cm = p.maxwellViscosity;
  const double kk = p.kelvinStiffness, rate = kk / p.kelvinViscosity;  // 1/τ
  const double s = std::sin(omega * t), c = std::cos(omega * t);
  // ∫0^t e^{−(t−s)/τ} cos(ωs) ds
  const double kelvin =
      (rate * c + omega * s - rate * std::exp(-rate * t)) / (rate * rate + omega * omega);
  const double periodic =
      (1.0 / km + 1.0 / kk) * s + (1.0 - c) / (omega * cm) - omega * kelvin / kk;
  return preload * rheology::creepCompliance(p, t) + amplitude * periodic;
}

// Rate of that overlap just after t = 0: what the free particle must move with from the start.
inline double sinusoidOverlapRateAtStart(const rheology::BurgersParameters& p, double preload,
                                         double amplitude, double omega) {
  return preload * (1.0 / p.maxwellViscosity + 1.0 / p.kelvinViscosity) +
         amplitude * omega / p.maxwellStiffness;
}

}  // namespace hmadem::verification
