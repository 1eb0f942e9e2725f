#pragma once
// The contact laws the engine can use, chosen once per material pair and dispatched outside the
// inner loop with std::visit (STYLE.md habit 2).

#include <variant>

#include "hmadem/contact/burgers_law.hpp"
#include "hmadem/contact/linear_law.hpp"

namespace hmadem {

using ContactModel = std::variant<LinearLaw, BurgersLaw>;

// Stiffness the time step must resolve for a contact of the given radii sum.
inline double maxStiffness(const ContactModel& model, double sumRadii) {
  return std::visit([&](const auto& law) { return law.maxStiffness(sumRadii); }, model);
}

}  // namespace hmadem
