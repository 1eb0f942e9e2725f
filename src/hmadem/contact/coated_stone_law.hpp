#pragma once
// Contact of two mastic-coated stones (issue 13): the founding document's Burgers mastic acting
// through a film of finite thickness, beside a rate-independent stone-on-stone contact.
//
// Geometry. Every stone of radius R carries a film of thickness t (the mastic shell: fine aggregate
// and binder below the cut-off, `[contact.film] thickness_um`). With δ = R_a + R_b − |x_a − x_b|
// the overlap of the stones themselves (negative while a gap separates them) and h = −δ the gap:
//   film compression  δ_f = δ + 2t          (contact while the coated spheres overlap, δ_f > 0)
//   stone bearing     δ_c = δ + 2t_r        (t_r = residual binder film on each stone)
//   squeezable film   a   = 2(t − t_r),  remaining r = a − δ_f = −δ_c
// Against a bare steel wall (a mirror particle, DESIGN.md) one film: t and t_r in place of 2t,
// 2t_r.
//
// Film. The Burgers element of burgers_law.hpp, driven by δ_f, with its Maxwell dashpot
// fluidity scaled by the remaining film:  1/C_m,eff = (r/a)/C_m  for r > 0, 0 once r ≤ 0.
// Why: the Maxwell dashpot is the mastic flowing out from between the stones; squeeze flow between
// two surfaces resists as 1/h (Reynolds lubrication, F = 6πμR*²ḣ/h, the form of YADE's
// `Lubrication`), so the viscosity rises as a/r from the mastic's own η1 at first touch and the
// creep stops when the squeezable film is used up. The Kelvin element and the Maxwell spring are
// unchanged (the film's elastic and delayed-elastic response). Under a constant force F the
// compression approaches a exponentially (filmCreepCompression below, the closed form). Because
// the factor is 1 − δ_f/a, today's Burgers closed forms hold to a relative 1 − r/a: to 1 % while
// less than 1 % of the film is used.
// The fluidity is taken at the current compression (explicit in it). A dashpot with a positive
// viscosity only dissipates whatever its value at each step, so the update stays passive.
//
// Stone core. Once δ_c > 0 the stones bear on each other through the residual film: a linear
// spring K_c = E_c·D (D = R_a + R_b, the same scaling as the Burgers parameters, appendix A2) in
// parallel with the film, and a tangential spring K_c/(2(1 + ν_c)) with a Coulomb slider
// |f_t| ≤ tan φ_c · f_c. Both elastic: no rate, no creep (the stones are granite, not mastic).
//
// Yield (optional, `[contact.film] yield_stress_kPa`). The film as a plastic material: its normal
// force is capped at σ_y over the flattened area of the coated contact, F_y = 2π·σ_y·R*·δ_f
// (a² = 2R*δ_f of two spheres, or a sphere on a plane), by a slider in series with the Burgers
// element (BurgersLaw's normalLimit). Where the force would exceed F_y the film flows out at once,
// whatever the rate: a rate-independent densification under the gyration's changing forces (a
// fine-aggregate mastic that yields, not only creeps). It hardens as the film is compressed (F_y
// grows with δ_f) and, like the creep, ends where the stones bear. Dissipative: the slider only
// takes displacement in the direction of the force.
//
// Slip compaction (optional, `[contact.film] slip_compaction` β). The film is a granular mastic
// (fine aggregate in binder): sheared between two stones that slide on it, it compacts and flows
// out of the gap, by a distance set by the slip, not by time. Each step a slider in series with
// the Burgers element takes Δu_p = β·(r/a)·|Δs_t| (Δs_t the tangential relative displacement of
// the stones this step, r/a the squeezable film left, as for the creep): the film's force drops
// by what that thinning is worth and the load pushes the stones closer. Rate-independent (a
// gyration at 30 or 60 rpm slides the stones by the same distance), it ends where the stones
// bear, and it only dissipates (Δu_p ≥ 0 against a compressive force). With a decay θ0
// (`slip_compaction_decay`) the rate also falls off exponentially with the film already used,
// Δu_p = β·(r/a)·e^{−(δ_f/a)/θ0}·|Δs_t|: the free-volume form of granular compaction (the rate
// falls as the packing tightens), whose film thins as θ0·ln(1 + βs/θ0) with the slip s while
// r ≈ a, a logarithm of the work done on it rather than a straight line.
// With an air exponent m (`slip_compaction_air_exponent`) the mastic squeezed out must find air to
// flow into: the rate is also multiplied by φ^m, φ the share of the specimen's pores still air
// (mix::poreAirShare, 1 − the VFA of the coarse skeleton's pores), which a wall driver
// (control::FilmOutflow) hands the law each step from the platen's height. The compaction slows as
// the mastic fills the pores and stops where the pore pressure starts; until a driver gives φ (the
// SGC's gyrations give it, its settle and preload do not) the film does not compact by slip.
// φ is the same for every contact (mean-field, as the pore pressure).
//
// Hot per-contact state: ContactHistory (104 bytes): the film's Burgers state as BurgersLaw keeps
// it, with `overlap` = δ_f of the previous step, and coreShear for the stone contact.

#include <cstdint>

#include "hmadem/contact/burgers_law.hpp"

namespace hmadem {

struct MasticFilmParameters {
  double thickness_m = 0.0;     // t, film on each stone (> 0)
  double residual_m = 0.0;      // t_r, film left on each stone when the stones bear (0 ≤ t_r < t)
  double yieldStress_Pa = 0.0;  // σ_y of the film (> 0), or 0: the film does not yield
  double slipCompaction = 0.0;  // β ≥ 0: film thinned per unit of slip, at first touch; 0: none
  double slipCompactionDecay = 0.0;  // θ0 in (0, 1]: its exponential fall-off; 0: none
  // m > 0: the rate × φ^m (φ the air share of the pores); 0: none
  double slipCompactionAirExponent = 0.0;
};

struct StoneCoreParameters {
  // Continuum form (with the mastic law's scaleWithRadii): K_c = E_c·(R_a + R_b). Default from
  // the stiffness convergence study of docs/validation/sgc.md ("Stone core stiffness").
  double youngsModulus_GPa = 0.3;
  // Direct contact form (with scaleWithRadii false, as verify-contact uses): K_c in N/m.
  double stiffness_N_per_m = 1.2e11;
  // Granite: ν ≈ 0.25; it only scales the tangential spring.
  double poisson = 0.25;
  // Stone on stone with a binder film: the same tan φ = 0.5 assumption as the mastic contact.
  double friction_angle_deg = 26.565051177077990;
};

class CoatedStoneLaw {
 public:
  // Bits of ContactHistory::flags, beside BurgersLaw's kSliding and kTensionCut.
  static constexpr std::uint32_t kStonesBear = 1u << 2;    // the stone core carries load
  static constexpr std::uint32_t kStoneSliding = 1u << 3;  // its Coulomb slider is active

  // Throws InputError (key = the TOML key under [contact.film] / [contact.core]) for a thickness
  // ≤ 0, a residual outside [0, thickness), a core stiffness ≤ 0, ν_c outside (−1, 0.5) or φ_c
  // outside [0°, 90°); the mastic parameters are checked by BurgersLaw.
  CoatedStoneLaw(const BurgersLawParameters& mastic, const MasticFilmParameters& film,
                 const StoneCoreParameters& core);

  // Film on each stone: the kernels widen the contact search by 2t for pairs and t for walls.
  double filmThickness() const { return film_.thickness_m; }
  const MasticFilmParameters& film() const { return film_; }
  const StoneCoreParameters& core() const { return core_; }
  const BurgersLaw& mastic() const { return mastic_; }

  // The share φ of the specimen's pores still air (control::FilmOutflow, each step); with an air
  // exponent the slip compaction goes as φ^m, without one φ changes nothing.
  void setPoreAirShare(double share);

  detail::BurgersStep step(double dt) const { return mastic_.step(dt); }
  ContactForce force(const ContactGeometry& g, ContactHistory& h, double dt) const {
    return force(g, h, step(dt));
  }
  ContactForce force(const ContactGeometry& g, ContactHistory& h,
                     const detail::BurgersStep& c) const;

  // Film and core in parallel: the sum of both stiffnesses the time step must resolve (normal, or
  // tangential on 2/7 of the mass, whichever is stiffer; see BurgersLaw::maxStiffness).
  double maxStiffness(double sumRadii) const;
  double coreStiffness(double sumRadii) const { return coreStiffness_ * mastic_.scaleOf(sumRadii); }
  // 2·sqrt(m/maxStiffness): the mass–spring limit of the stiffest mode (burgersCriticalTimeStep).
  double criticalTimeStep(double effectiveMass, double sumRadii) const;

 private:
  BurgersLaw mastic_;
  MasticFilmParameters film_;
  StoneCoreParameters core_;
  double residualRatio_ = 0.0;   // t_r / t
  double coreStiffness_ = 0.0;   // K_c per unit of scale
  double coreShearRatio_ = 0.0;  // 1/(2(1 + ν_c))
  double coreFriction_ = 0.0;    // tan φ_c
  double slipOutflow_ = 1.0;     // φ^m; 0 with an air exponent until a platen gives φ
};

// Closed form of the film's creep under a constant force F applied at t = 0 (the contact-form
// element e: K_m, C_m, K_k, C_k), while the stones do not bear (F/K_m + F/K_k < a):
//   δ_f = F/K_m + u_k + u_d,  u_k = (F/K_k)(1 − e^{−t/τ}),  τ = C_k/K_k,
//   u̇_d = (F/C_m)(r/a) = λ (a − δ_f),  λ = F/(C_m a)
// ⇒ u_d = A(1 − e^{−λt}) + λB/(λ − 1/τ)·(e^{−t/τ} − e^{−λt}),  A = a − F/K_m − F/K_k, B = F/K_k
// (λτ = 1: the second term is λBt·e^{−λt}). δ_f → a: the creep saturates at the squeezable film.
// As a → ∞ it tends to the Burgers creep of eq. 3.5.
double filmCreepCompression(const rheology::BurgersParameters& e, double force, double allowance,
                            double t);

inline ContactForce CoatedStoneLaw::force(const ContactGeometry& g, ContactHistory& h,
                                          const detail::BurgersStep& c) const {
  const double filmOverlap = g.overlap + g.film;
  if (!(filmOverlap > 0.0)) {
    h = ContactHistory{};
    return {};
  }
  const double scale = mastic_.scaleOf(g.sumRadii);
  const double residual = residualRatio_ * g.film;  // both residual films (one against a wall)
  const double allowance = g.film - residual;       // a > 0
  const double coreOverlap = g.overlap + residual;  // δ_c = −r
  const double yieldLimit = film_.yieldStress_Pa > 0.0
                                ? 2.0 * kPi * film_.yieldStress_Pa * g.effectiveRadius * filmOverlap
                                : BurgersLaw::kNoLimit;  // F_y = 2π σ_y R* δ_f
  ContactForce f;
  if (h.active == 0) {
    f = mastic_.touch(filmOverlap, scale, h, yieldLimit);
  } else {
    const double fluidity = coreOverlap < 0.0 ? -coreOverlap / allowance : 0.0;  // r/a
    double flow = 0.0;  // Δu_p = β (r/a) |Δs_t|
    if (film_.slipCompaction > 0.0 && fluidity > 0.0) {
      const Vec3& n = g.normal;
      const Vec3 slip = (g.relativeVelocity - g.relativeVelocity.dot(n) * n) * c.dt;
      double rate = film_.slipCompaction * fluidity * slipOutflow_;
      if (film_.slipCompactionDecay > 0.0)
        rate *= std::exp(-(1.0 - fluidity) / film_.slipCompactionDecay);
      flow = rate * slip.norm();
    }
    f = mastic_.advance(g, filmOverlap, scale, h, mastic_.withMaxwellFluidity(c, fluidity),
                        yieldLimit, flow);
  }
  if (!(coreOverlap > 0.0)) {
    h.coreShear.setZero();
    return f;
  }
  const double kn = coreStiffness_ * scale;
  const double fc = kn * coreOverlap;
  const Vec3& n = g.normal;
  rotateIntoTangentPlane(h.coreShear, n);
  h.coreShear -=
      (kn * coreShearRatio_ * c.dt) * (g.relativeVelocity - g.relativeVelocity.dot(n) * n);
  const double limit = coreFriction_ * fc;
  const double magnitude2 = h.coreShear.squaredNorm();
  h.flags |= kStonesBear;
  if (magnitude2 > limit * limit) {
    h.coreShear *= limit / std::sqrt(magnitude2);
    h.flags |= kStoneSliding;
  }
  f.normal += fc;
  f.tangential += h.coreShear;
  return f;
}

}  // namespace hmadem
