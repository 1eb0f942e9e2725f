#pragma once
// Closed forms of the Burgers model: a Maxwell element (spring K_m, dashpot C_m) in series with a
// Kelvin element (spring K_k, dashpot C_k). Chapter 3 of the founding document. The formulas are
// unit-agnostic: continuum moduli (MPa, MPa·s) give moduli; contact parameters (N/m, N·s/m) give
// contact stiffnesses. These are the one place both the fitter and the contact verification use.

#include <cmath>
#include <complex>

namespace hmadem::rheology {

struct BurgersParameters {
  double maxwellStiffness = 0.0;  // K_m (or E1)
  double maxwellViscosity = 0.0;  // C_m (or η1)
  double kelvinStiffness = 0.0;   // K_k (or E2)
  double kelvinViscosity = 0.0;   // C_k (or η2)
};

// Creep compliance under a unit step of force (eq. 3.5).
inline double creepCompliance(const BurgersParameters& p, double t) {
  return 1.0 / p.maxwellStiffness + t / p.maxwellViscosity +
         (1.0 - std::exp(-p.kelvinStiffness * t / p.kelvinViscosity)) / p.kelvinStiffness;
}

// Complex compliance D* = D' − i D'' (eq. 3.10), omega in rad/s.
inline std::complex<double> complexCompliance(const BurgersParameters& p, double omega) {
  const std::complex<double> i(0.0, 1.0);
  return 1.0 / p.maxwellStiffness + 1.0 / (i * omega * p.maxwellViscosity) +
         1.0 / (p.kelvinStiffness + i * omega * p.kelvinViscosity);
}

// Storage and loss compliance D', D'' as written in eq. 3.16.
inline double storageCompliance(const BurgersParameters& p, double omega) {
  const double kk = p.kelvinStiffness, ck = p.kelvinViscosity;
  return 1.0 / p.maxwellStiffness + kk / (kk * kk + omega * omega * ck * ck);
}
inline double lossCompliance(const BurgersParameters& p, double omega) {
  const double kk = p.kelvinStiffness, ck = p.kelvinViscosity;
  return 1.0 / (omega * p.maxwellViscosity) + omega * ck / (kk * kk + omega * omega * ck * ck);
}

// Dynamic modulus |E*| = 1 / sqrt(D'² + D''²) (eq. 3.16).
inline double dynamicModulus(const BurgersParameters& p, double omega) {
  return 1.0 / std::hypot(storageCompliance(p, omega), lossCompliance(p, omega));
}

// Phase angle δ = atan(D''/D') in radians (eq. 3.13).
inline double phaseAngle(const BurgersParameters& p, double omega) {
  return std::atan2(lossCompliance(p, omega), storageCompliance(p, omega));
}

// Coefficients of the Burgers constitutive equation p2 σ'' + p1 σ' + σ = q2 ε'' + q1 ε'.
struct BurgersOperator {
  double p1, p2, q1, q2;
};
inline BurgersOperator burgersOperator(const BurgersParameters& p) {
  const double km = p.maxwellStiffness, cm = p.maxwellViscosity;
  const double kk = p.kelvinStiffness, ck = p.kelvinViscosity;
  return {cm / km + cm / kk + ck / kk, cm * ck / (km * kk), cm, cm * ck / kk};
}

// Relaxation modulus under a unit step of strain (or overlap): the force of fig. 2.7/2.8,
// f(t) = A e^{z1 t} + B e^{z2 t} with z the roots of a2 s² + a1 s + 1 = 0 (a1 = p1, a2 = p2).
inline double relaxationModulus(const BurgersParameters& p, double t) {
  const BurgersOperator op = burgersOperator(p);
  const double root = std::sqrt(op.p1 * op.p1 - 4.0 * op.p2);  // > 0 for positive parameters
  const double r1 = (op.p1 - root) / (2.0 * op.p2);
  const double r2 = (op.p1 + root) / (2.0 * op.p2);
  return ((op.q1 - op.q2 * r1) * std::exp(-r1 * t) - (op.q1 - op.q2 * r2) * std::exp(-r2 * t)) /
         root;
}

}  // namespace hmadem::rheology
