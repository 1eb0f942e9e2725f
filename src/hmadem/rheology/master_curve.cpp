#include "hmadem/rheology/master_curve.hpp"

namespace hmadem::rheology {

std::string shiftFormName(ShiftForm form) {
  switch (form) {
    case ShiftForm::Wlf:
      return "wlf";
    case ShiftForm::Arrhenius:
      return "arrhenius";
    case ShiftForm::Polynomial:
      return "polynomial";
    case ShiftForm::None:
      break;
  }
  return "none";
}

int shiftCoefficientCount(ShiftForm form, int polynomialDegree) {
  switch (form) {
    case ShiftForm::Wlf:
      return 2;
    case ShiftForm::Arrhenius:
      return 1;
    case ShiftForm::Polynomial:
      return polynomialDegree;
    case ShiftForm::None:
      break;
  }
  return 0;
}

std::vector<std::string> ShiftFunction::coefficientNames() const {
  switch (form) {
    case ShiftForm::Wlf:
      return {"C1", "C2"};
    case ShiftForm::Arrhenius:
      return {"activation_energy_kJ_per_mol"};
    case ShiftForm::Polynomial:
      if (coefficients.size() > 1) return {"a1", "a2"};
      return {"a1"};
    case ShiftForm::None:
      break;
  }
  return {};
}

}  // namespace hmadem::rheology
