#pragma once
// Two film thicknesses of a mix, for the coated-stone contact (contact/coated_stone_law.hpp);
// both facts in ../shared/reference/film-thickness.md.
//
// Mastic shell (what [contact.film] thickness_um defaults to): the mastic of eq. 4-1 (fine
// aggregate below the cut-off plus effective binder, V_mastic = (V_FA/V_CA + V_be/V_CA)·V_CA)
// spread evenly over the simulated particles as a shell of one thickness t:
//   Σ_i (4π/3)[(R_i + t)³ − R_i³] = V_mastic
// so that a coated particle holds its share of the mastic and the specimen's volume bookkeeping
// is the one eq. 4-1 makes.
//
// Binder film (what [contact.film] residual_um defaults to): the surface-area method (Hveem; NCAT
// and state DOT practice), T_F [µm] = 1000·P_be/(P_s·G_b·SA), SA = Σ factor·P_passing/100 over
// the maximum size and 4.75 … 0.075 mm. It is the binder coating every aggregate particle, about
// 8–15 µm in dense mixes: what stays between two stones when the mastic has been squeezed out.

#include <optional>
#include <vector>

#include "hmadem/mix/mix_design.hpp"

namespace hmadem::mix {

// Aggregate surface area (m²/kg) by the surface-area factors; nullopt when the gradation does not
// reach the 0.075 mm sieve (the method needs every sieve; the largest factors are the finest).
std::optional<double> aggregateSurfaceArea_m2_per_kg(const Gradation& gradation);

// T_F in µm; nullopt without the 0.075 mm sieve.
std::optional<double> binderFilmThickness_um(const MixDesign& mix);

// Shell thickness t (m) that holds `masticToCoarse` times the particles' volume, radii in m.
// Solved by Newton's method on the monotone cubic (unique root, to 1e-12 relative). 0 for an
// empty list or a zero ratio.
double masticShellThickness_m(const std::vector<double>& radii_m, double masticToCoarse);

}  // namespace hmadem::mix
