#pragma once
// The contact laws the engine can use, chosen once per material pair and dispatched outside the
// inner loop with std::visit (STYLE.md habit 2).

#include <variant>

#include "hmadem/contact/burgers_law.hpp"
#include "hmadem/contact/coated_stone_law.hpp"
#include "hmadem/contact/linear_law.hpp"

namespace hmadem {

using ContactModel = std::variant<LinearLaw, BurgersLaw, CoatedStoneLaw>;

// Stiffness the time step must resolve for a contact of the given radii sum.
inline double maxStiffness(const ContactModel& model, double sumRadii) {
  return std::visit([&](const auto& law) { return law.maxStiffness(sumRadii); }, model);
}

// Film on each particle (CoatedStoneLaw), 0 for bare particles: how much farther than the sum
// of the radii a contact reaches (2× for a pair, 1× against a wall).
inline double filmThickness(const ContactModel& model) {
  return std::visit([](const auto& law) { return law.filmThickness(); }, model);
}

}  // namespace hmadem
