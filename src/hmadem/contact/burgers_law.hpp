#pragma once
// Burgers viscoelastic contact law for the hot mastic between aggregates (chapter 2 of the
// founding document, eq. 2.25–2.40; parameters after appendix A2 and table 3.1).
//
// In the normal and in the shear direction a Maxwell element (spring K_m, dashpot C_m) in series
// with a Kelvin element (spring K_k ‖ dashpot C_k), advanced by the centered-difference update
//   f(t+1)   = [ Δu + (1 − B/A)·u_k(t) − D·f(t) ] / C                       (eq. 2.37)
//   u_k(t+1) = [ B·u_k(t) + Δt/(2C_k)·(f(t+1) + f(t)) ] / A                 (eq. 2.28)
// with A = 1 + K_kΔt/(2C_k), B = 1 − K_kΔt/(2C_k), C = Δt/(2C_kA) + 1/K_m + Δt/(2C_m),
// D = Δt/(2C_kA) − 1/K_m + Δt/(2C_m). The scheme is the trapezoidal rule on the element, so it is
// second-order accurate in Δt and unconditionally stable for the element by itself.
//
// Choices this law makes (documented in docs/validation/burgers.md as well):
//  * Normal increment Δu = g.overlap − h.overlap, the SIGNED change of overlap, as eq. 2.36–2.37
//    say. (Appendix A2 uses |n·v_rel|·n, which makes a separating contact push harder: a bug.)
//  * New contact (h.active == 0): u_k = 0, f0 = K_m·u0 (eq. 2.38–2.40), shear force zero.
//  * Shear: per component of Δu_s = (v_rel − (v_rel·n) n)·Δt with the same update; the carried
//    shear force and shear Kelvin displacement are first rotated into the current tangent plane
//    (rotateIntoTangentPlane). The force on particle i opposes the element's stretch
//    (the ∓ of eq. 2.16–2.37): tangential = −s, with s the element force.
//  * Coulomb cap |f_s| ≤ tan(φ)·max(f_n, 0). While sliding, a frictional slider in series takes
//    the excess displacement: the element force is the capped force and the Kelvin element is
//    advanced with the force it actually carries (eq. 2.28 with the capped f). Appendix A2 instead
//    advances u_k with the uncapped force, which lets a sliding contact store energy it never had.
//  * Tension: by default none. When the update gives f_n < 0 while still overlapping, the force
//    applied and stored is 0 and the Kelvin element is advanced with that zero force — the Maxwell
//    spring is relaxed and the Maxwell dashpot/opening gap takes the rest of the displacement, so
//    the element state is exactly that of a Burgers element carrying zero force. With
//    allowTension the (adhesive) tensile force is kept.
//  * Radius: contact parameters are the continuum ones times D = g.sumRadii (appendix A2, "Dinit
//    = Da + Db"); a wall acts as a mirror particle, so the engine passes sumRadii = 2R. Shear
//    parameters are the normal ones divided by 2(1 + ν) (seed-figures table).
//  * A contact whose overlap is ≤ 0 gets no force and its history is reset, so the next touch is
//    a new contact.
//
// Hot per-contact state: ContactHistory (80 bytes) — normalForce = f(t), normalKelvin = u_k(t),
// overlap = u(t), shearForce = −s(t) (force on i), shearKelvin = u_k,s(t), flags (sliding, cut).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "hmadem/contact/contact_geometry.hpp"
#include "hmadem/rheology/burgers_model.hpp"

namespace hmadem {

// Definition of a Burgers law. Either the continuum form (table 3.1 units: MPa, MPa·s), scaled by
// D = R_a + R_b per contact (scaleWithRadii = true, the default), or the direct contact form
// (N/m, N·s/m, as `hmadem verify-contact` takes them; scaleWithRadii = false). In both forms the
// shear parameters are the normal ones divided by 2(1 + ν).
struct BurgersLawParameters {
  // Continuum form. Defaults: Superpave mastic at 150 °C, table 3.1 of the founding document.
  double E1_MPa = 19.960;        // Maxwell spring
  double eta1_MPa_s = 1030.856;  // Maxwell dashpot
  double E2_MPa = 19.255;        // Kelvin spring
  double eta2_MPa_s = 3.717;     // Kelvin dashpot
  bool scaleWithRadii = true;    // false: use the direct contact form below, whatever D is

  // Direct contact form (normal direction), used when scaleWithRadii is false. Defaults: the
  // verification case of fig. 2.7/2.8.
  double Km_N_per_m = 1.2e8;
  double Cm_N_s_per_m = 3e8;
  double Kk_N_per_m = 1.2e8;
  double Ck_N_s_per_m = 3e8;

  // Not stated in the document (seed-figures "Not stated"). ν = 0.35 is the value pavement
  // design (AASHTO MEPDG) assumes for asphalt concrete; it only scales the shear parameters.
  double poisson = 0.35;
  // Not stated in the document either. tan φ = 0.5 (φ = 26.565°) is a common inter-particle
  // friction coefficient for aggregate in DEM studies; it is an assumption, not a seed number.
  double friction_angle_deg = 26.565051177077990;
  bool allowTension = false;  // false: no tension while overlapping (see the header comment)
};

namespace detail {

// Coefficients of eq. 2.28/2.37 for one step, per unit of scale. With K = k·S and C = c·S
// (S = D in the continuum form, 1 in the direct form) the ratio K_k/C_k, hence A and B, and the
// products C·S, D·S and gain·S do not depend on S; and the shear compliances are the normal ones
// times 2(1 + ν), so D/C is the same in both directions. One set serves every contact and both
// directions: three divisions a contact (1/A, 1/Ĉ, 1/S).
struct BurgersStep {
  double dt;
  double kelvinDecay;  // B/A
  double kelvinLoad;   // 1 − B/A
  double gainHat;      // Δt/(2 c_k A)        (gain = gainHat/S)
  double invCHat;      // 1/(C·S)
  double dOverC;       // D/C
};

inline BurgersStep burgersStep(double dt, double kelvinRate, double invKm, double invTwoCm,
                               double invTwoCk) {
  const double r = 0.5 * dt * kelvinRate;  // K_k Δt / (2 C_k)
  const double invA = 1.0 / (1.0 + r);
  const double gainHat = dt * invTwoCk * invA;
  const double cHat = gainHat + invKm + dt * invTwoCm;
  const double invCHat = 1.0 / cHat;
  return {dt, (1.0 - r) * invA, 2.0 * r * invA, gainHat, invCHat, (cHat - 2.0 * invKm) * invCHat};
}

}  // namespace detail

// One Burgers element in SI contact units: K in N/m, C in N·s/m.
using BurgersElement = rheology::BurgersParameters;

class BurgersLaw {
 public:
  // Bits of ContactHistory::flags set by this law at each step.
  static constexpr std::uint32_t kSliding = 1u << 0;     // Coulomb cap active
  static constexpr std::uint32_t kTensionCut = 1u << 1;  // normal force clipped to zero
  static constexpr std::uint32_t kYielded = 1u << 4;     // normal force held at its yield limit

  // Throws InputError (key = the field name) for non-positive stiffness/viscosity, ν outside
  // (−1, 0.5) or a friction angle outside [0°, 90°).
  explicit BurgersLaw(const BurgersLawParameters& parameters = {});

  ContactForce force(const ContactGeometry& g, ContactHistory& h, double dt) const {
    return force(g, h, step(dt));
  }
  // The coefficients of eq. 2.28/2.37 depend on Δt alone: a kernel computes them once per sweep
  // (three divisions saved per contact) and passes them to every contact.
  detail::BurgersStep step(double dt) const {
    return detail::burgersStep(dt, kelvinRate_, invKmNormal_, invTwoCmNormal_, invTwoCkNormal_);
  }
  ContactForce force(const ContactGeometry& g, ContactHistory& h,
                     const detail::BurgersStep& c) const;

  // The two halves of force(), for laws built on this element (CoatedStoneLaw): `overlap` is what
  // drives the element (here the overlap of the spheres; there the compression of the film) and
  // `scale` is D = R_a + R_b in the continuum form, 1 in the direct form.
  // touch: a new contact (eq. 2.38–2.40); advance: one step of eq. 2.28/2.37.
  // `normalLimit` (N) caps the normal force the way the tension cut floors it: a plastic slider in
  // series takes the excess displacement, and the Kelvin element is advanced with the force the
  // element carries (CoatedStoneLaw's yielding film); infinite for the law itself.
  // `seriesFlow` (m) is displacement a slider in series takes this step whatever the force (the
  // film compacted by slip, CoatedStoneLaw): the element is driven by δ − δ_prev − seriesFlow.
  double scaleOf(double sumRadii) const { return parameters_.scaleWithRadii ? sumRadii : 1.0; }
  ContactForce touch(double overlap, double scale, ContactHistory& h,
                     double normalLimit = kNoLimit) const;
  ContactForce advance(const ContactGeometry& g, double overlap, double scale, ContactHistory& h,
                       const detail::BurgersStep& c, double normalLimit = kNoLimit,
                       double seriesFlow = 0.0) const;
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();
  // The step coefficients with the Maxwell dashpot's fluidity scaled by w in [0, 1]
  // (1/C_m → w/C_m, in normal and shear alike): w = 0 locks the dashpot. One division.
  detail::BurgersStep withMaxwellFluidity(const detail::BurgersStep& c, double w) const {
    const double cHat = c.gainHat + invKmNormal_ + w * c.dt * invTwoCmNormal_;
    detail::BurgersStep out = c;
    out.invCHat = 1.0 / cHat;
    out.dOverC = (cHat - 2.0 * invKmNormal_) * out.invCHat;
    return out;
  }

  // Contact parameters of this law for a contact with R_a + R_b = sumRadii (ignored in the
  // direct form): the oracles of the closed forms in rheology/burgers_model.hpp.
  BurgersElement normalElement(double sumRadii) const;
  BurgersElement shearElement(double sumRadii) const;
  double frictionCoefficient() const { return friction_; }
  double filmThickness() const { return 0.0; }  // the mastic acts from the spheres' surfaces
  // Stiffness the engine's time step must resolve (contact_model.hpp): K_m in the normal mode;
  // in the tangential mode K_m/(2(1 + ν)) acting on 2/7 of the mass (see criticalTimeStep), i.e.
  // 3.5·K_m/(2(1 + ν)) on the full mass. The larger of the two.
  double maxStiffness(double sumRadii) const {
    return normalElement(sumRadii).maxwellStiffness * std::max(1.0, 3.5 / shearFactor_);
  }
  const BurgersLawParameters& parameters() const { return parameters_; }

  // Largest stable Δt of the explicit engine with this law for a contact of effective mass
  // `effectiveMass` (burgersCriticalTimeStep): the normal mode with the effective mass, the
  // tangential mode with 2/7 of it (free solid spheres: a tangential force also spins both
  // spheres, which adds R²m/I = 5/2 to the contact-point acceleration). The smaller of the two.
  double criticalTimeStep(double effectiveMass, double sumRadii) const;

 private:
  BurgersLawParameters parameters_;
  BurgersElement unit_;  // normal element per unit of scale (SI)
  // Element per unit of scale (per metre of D when scaleWithRadii, else absolute), as inverses.
  double kelvinRate_ = 0.0;      // K_k/C_k (1/s), identical in normal and shear
  double invKmNormal_ = 0.0;     // 1/K_m
  double invTwoCmNormal_ = 0.0;  // 1/(2 C_m)
  double invTwoCkNormal_ = 0.0;  // 1/(2 C_k)
  double kmNormal_ = 0.0;        // K_m, for eq. 2.40
  double shearFactor_ = 0.0;     // 2(1 + ν): shear compliances are normal ones times this
  double invShearFactor_ = 0.0;
  double friction_ = 0.0;  // tan φ
};

// Critical time step of a point mass m on one Burgers element, integrated as the engine does
// (leapfrog: force from the current overlap, then v += −f/m·Δt, u += v·Δt) with the update of
// eq. 2.28/2.37: Δt_c = 2·sqrt(m/K_m), whatever the dashpots.
// Why: leapfrog on a linear contact loses stability when an eigenvalue of the step reaches −1
// (the mode that flips sign every step). For that mode the centered averages (f(t+1) + f(t))/2
// and (u_k(t+1) + u_k(t))/2 vanish, so both dashpots and the Kelvin spring carry nothing and the
// element is exactly the Maxwell spring K_m: the mass–spring limit 2·sqrt(m/K_m). No complex
// eigenvalue leaves the unit circle earlier (the dashpots only dissipate);
// test_contact_burgers_stability checks both against the spectral radius of the step and a
// direct integration.
double burgersCriticalTimeStep(const BurgersElement& element, double mass);

// The per-contact update, inline: it runs in the engine's innermost loop (STYLE.md habit 2).
inline ContactForce BurgersLaw::force(const ContactGeometry& g, ContactHistory& h,
                                      const detail::BurgersStep& c) const {
  if (!(g.overlap > 0.0)) {
    h = ContactHistory{};
    return {};
  }
  const double scale = scaleOf(g.sumRadii);
  if (h.active == 0) return touch(g.overlap, scale, h);
  return advance(g, g.overlap, scale, h, c);
}

// Eq. 2.38–2.40: all of the first overlap is in the Maxwell spring.
inline ContactForce BurgersLaw::touch(double overlap, double scale, ContactHistory& h,
                                      double normalLimit) const {
  h = ContactHistory{};
  h.active = 1;
  h.overlap = overlap;
  h.normalForce = kmNormal_ * scale * overlap;
  if (h.normalForce > normalLimit) {
    h.normalForce = normalLimit;
    h.flags |= kYielded;
  }
  return {h.normalForce, Vec3::Zero()};
}

inline ContactForce BurgersLaw::advance(const ContactGeometry& g, double overlap, double scale,
                                        ContactHistory& h, const detail::BurgersStep& c,
                                        double normalLimit, double seriesFlow) const {
  const double invScale = parameters_.scaleWithRadii ? 1.0 / scale : 1.0;
  h.flags = 0;

  // Normal direction, driven by the signed change of overlap (eq. 2.36–2.37).
  const double du = overlap - h.overlap - seriesFlow;
  double fn = (du + c.kelvinLoad * h.normalKelvin) * (scale * c.invCHat) - c.dOverC * h.normalForce;
  if (fn < 0.0 && !parameters_.allowTension) {
    fn = 0.0;  // no tension: the element carries zero force, the Kelvin part recovers freely
    h.flags |= kTensionCut;
  } else if (fn > normalLimit) {
    fn = normalLimit;  // yield: the slider flows, the element carries the limit
    h.flags |= kYielded;
  }
  const double gain = c.gainHat * invScale;
  h.normalKelvin = c.kelvinDecay * h.normalKelvin + gain * (fn + h.normalForce);
  h.normalForce = fn;
  h.overlap = overlap;

  // Shear direction: same element with compliances 2(1 + ν) times larger, per component of the
  // tangential displacement increment; the carried state follows the contact frame.
  const Vec3& n = g.normal;
  rotateIntoTangentPlane(h.shearForce, n);
  rotateIntoTangentPlane(h.shearKelvin, n);
  const Vec3 dus = (g.relativeVelocity - g.relativeVelocity.dot(n) * n) * c.dt;
  const Vec3 s0 = -h.shearForce;  // element force (stretch positive); the force on i opposes it
  Vec3 s1 =
      (dus + c.kelvinLoad * h.shearKelvin) * (scale * c.invCHat * invShearFactor_) - c.dOverC * s0;
  const double limit = friction_ * std::max(fn, 0.0);
  const double magnitude2 = s1.squaredNorm();
  if (magnitude2 > limit * limit) {
    s1 *= limit / std::sqrt(magnitude2);  // a slider in series takes the excess displacement
    h.flags |= kSliding;
  }
  h.shearKelvin = c.kelvinDecay * h.shearKelvin + (gain * shearFactor_) * (s1 + s0);
  h.shearForce = -s1;
  return {fn, h.shearForce};
}

}  // namespace hmadem
