// hmadem._core, part two: the formulas the scripts used to retype, from the C++ that owns them
// (issue 19: "scripts/ no longer re-implements any formula of the C++"): the sigmoidal master
// curve and its temperature shifts (rheology/master_curve.hpp, eq. 3.23 and 3.22), the layers
// and regions of `hmadem voids` (analysis/air_void_distribution.hpp, chapter 7) and the
// specimens of a study plan (study/study_plan.hpp).

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <string>
#include <vector>

#include "hmadem/analysis/air_void_distribution.hpp"
#include "hmadem/analysis/specimen_bounds.hpp"
#include "hmadem/contact/burgers_law.hpp"
#include "hmadem/control/apa_wheel.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/protocol/vibratory_definition.hpp"
#include "hmadem/rheology/master_curve.hpp"
#include "hmadem/study/study_plan.hpp"

namespace py = pybind11;

void bindFormulas(py::module_& m);  // called by hmadem_python.cpp's PYBIND11_MODULE

namespace {

using hmadem::InputError;
using hmadem::rheology::ShiftForm;

constexpr double kMm = 1e-3;  // as the voids report converts: mm * kMm, m / kMm

// A shift function by the name fit.json writes ("none", "wlf", "arrhenius", "polynomial") with
// the coefficients in fit.json's order; a wrong name or count is an InputError naming the key.
hmadem::rheology::ShiftFunction shiftFunction(const std::string& form,
                                              const std::vector<double>& coefficients,
                                              double referenceTemperature_C) {
  static const std::map<std::string, ShiftForm> forms = {{"none", ShiftForm::None},
                                                         {"wlf", ShiftForm::Wlf},
                                                         {"arrhenius", ShiftForm::Arrhenius},
                                                         {"polynomial", ShiftForm::Polynomial}};
  const auto found = forms.find(form);
  if (found == forms.end()) {
    throw InputError({"", "shift", std::nullopt, "none, wlf, arrhenius or polynomial"},
                     "is \"" + form + "\"");
  }
  const std::size_t n = coefficients.size();
  const bool countOk =
      found->second == ShiftForm::Polynomial
          ? (n == 1 || n == 2)
          : static_cast<int>(n) == hmadem::rheology::shiftCoefficientCount(found->second);
  if (!countOk) {
    const char* expected = found->second == ShiftForm::Wlf         ? "2 (C1, C2)"
                           : found->second == ShiftForm::Arrhenius ? "1 (Ea in kJ/mol)"
                           : found->second == ShiftForm::None      ? "0"
                                                                   : "1 or 2 (a1[, a2])";
    throw InputError({"", "coefficients", std::nullopt, expected},
                     std::to_string(n) + " coefficients for the " + form + " shift");
  }
  return {found->second, referenceTemperature_C, coefficients};
}

// log10 a_T(T) (eq. 3.22), as the fitter and fit.json compute it.
double log10ShiftFactor(const std::string& form, const std::vector<double>& coefficients,
                        double temperature_C, double referenceTemperature_C) {
  return shiftFunction(form, coefficients, referenceTemperature_C).log10At(temperature_C);
}

// log10 |E*| in MPa of the sigmoid (eq. 3.23) at frequency f and temperature T: the
// MasterCurve of the fitter.
double masterCurveLog10Modulus(const std::vector<double>& sigmoid, const std::string& form,
                               const std::vector<double>& coefficients,
                               double referenceTemperature_C, double frequency_Hz,
                               double temperature_C) {
  if (sigmoid.size() != 4) {
    throw InputError({"", "sigmoid", std::nullopt, "4 numbers (delta, alpha, beta, gamma)"},
                     std::to_string(sigmoid.size()) + " numbers");
  }
  if (!(frequency_Hz > 0.0)) {
    throw InputError({"", "frequency_Hz", std::nullopt, "> 0"},
                     "is " + std::to_string(frequency_Hz));
  }
  hmadem::rheology::MasterCurve curve;
  curve.sigmoid = {sigmoid[0], sigmoid[1], sigmoid[2], sigmoid[3]};
  curve.shift = shiftFunction(form, coefficients, referenceTemperature_C);
  return curve.log10Modulus_MPa(frequency_Hz, temperature_C);
}

py::list piecesList(const std::vector<hmadem::analysis::AirVoidPiece>& pieces, bool box) {
  py::list out;
  for (const auto& p : pieces) {
    py::dict d;
    d["lower_mm"] = p.lower_m / kMm;
    d["upper_mm"] = p.upper_m / kMm;
    if (box) {
      d["lower_y_mm"] = p.lower_y_m / kMm;
      d["upper_y_mm"] = p.upper_y_m / kMm;
    }
    d["volume_mm3"] = p.volume_m3 / (kMm * kMm * kMm);
    out.append(d);
  }
  return out;
}

// The layers and regions `hmadem voids` measures in, for a specimen of the given bounds (mm).
py::dict voidsGeometry(int layers, int regions, const std::string& shape, double diameter_mm,
                       double length_mm, double width_mm, double height_mm, double bottom_mm) {
  hmadem::analysis::SpecimenBounds bounds;
  if (shape == "cylinder") {
    bounds.shape = hmadem::analysis::SpecimenShape::cylinder;
  } else if (shape == "box") {
    bounds.shape = hmadem::analysis::SpecimenShape::box;
  } else {
    throw InputError({"", "shape", std::nullopt, "cylinder or box"}, "is \"" + shape + "\"");
  }
  bounds.diameter_m = diameter_mm * kMm;
  bounds.length_m = length_mm * kMm;
  bounds.width_m = width_mm * kMm;
  bounds.height_m = height_mm * kMm;
  bounds.bottom_m = bottom_mm * kMm;
  const auto pieces = hmadem::analysis::airVoidPieces(bounds, layers, regions);
  const bool box = bounds.shape == hmadem::analysis::SpecimenShape::box;
  py::dict out;
  out["layers"] = piecesList(pieces.layers, box);
  out["regions"] = piecesList(pieces.regions, box);
  return out;
}

// Every specimen of a study plan, as `hmadem study PLAN` runs them: name, row, replicate, seed,
// base scenario and the --set overrides in the order the run gets them.
py::list studyCases(const std::string& planPath) {
  const hmadem::study::StudyPlan plan = hmadem::study::readStudyPlan(planPath);
  py::list cases;
  for (const auto& s : hmadem::study::expandSpecimens(plan)) {
    py::dict c;
    c["number"] = s.number;
    c["name"] = s.name;
    c["row"] = s.row->id;
    c["replicate"] = s.replicate;
    c["seed"] = s.seed;
    c["base_scenario"] = s.baseScenario;
    c["overrides"] = s.overrides;
    py::dict levels;
    for (const auto& [factor, level] : s.row->levels) levels[py::str(factor)] = level.label;
    c["levels"] = levels;
    c["codes"] = s.codes;
    cases.append(c);
  }
  return cases;
}

// The contact form of a Burgers mastic (table 3.1 units) between two spheres with
// R_a + R_b = sumRadii_m: the law's parameters times D (appendix A2), normal or shear
// (divided by 2(1 + ν)), as the contact law applies them.
py::dict burgersContactElement(double E1, double eta1, double E2, double eta2, double sumRadii_m,
                               bool shear) {
  hmadem::BurgersLawParameters p;
  p.E1_MPa = E1;
  p.eta1_MPa_s = eta1;
  p.E2_MPa = E2;
  p.eta2_MPa_s = eta2;
  if (!(sumRadii_m > 0.0)) {
    throw InputError({"", "sum_radii_m", std::nullopt, "> 0"}, "is " + std::to_string(sumRadii_m));
  }
  const hmadem::BurgersLaw law(p);
  const auto e = shear ? law.shearElement(sumRadii_m) : law.normalElement(sumRadii_m);
  py::dict d;
  d["Km"] = e.maxwellStiffness;
  d["Cm"] = e.maxwellViscosity;
  d["Kk"] = e.kelvinStiffness;
  d["Ck"] = e.kelvinViscosity;
  return d;
}

// F_vib on the vibratory compactor's head at an eccentric setting (table 5.1 × the vibrators),
// as a [vibratory] table with that setting and no vibration_force_N gets it.
double vibrationForce_N(int setting, int vibrators) {
  if (setting < 1 || setting > 6) {
    throw InputError({"", "eccentric_setting", std::nullopt, "1 to 6 (table 5.1)"},
                     "is " + std::to_string(setting));
  }
  hmadem::protocol::VibratoryDefinition v;
  v.eccentricSetting = setting;
  if (vibrators > 0) v.vibrators = vibrators;
  return v.amplitude_N();
}

// Table 6.1: the APA's seconds per cycle (a forward and a backward pass) at a speed setting.
double apaCyclePeriod_s(int setting) {
  const auto period = hmadem::control::apaCyclePeriod_s(setting);
  if (!period) {
    throw InputError({"", "speed_setting", std::nullopt, "one of 10, 20, 30, 40, 50"},
                     "is " + std::to_string(setting));
  }
  return *period;
}

}  // namespace

void bindFormulas(py::module_& m) {
  m.def("vibration_force_N", &vibrationForce_N, py::arg("eccentric_setting"), py::arg("vibrators"));
  m.def("apa_cycle_period_s", &apaCyclePeriod_s, py::arg("speed_setting"));
  m.def("burgers_contact_element", &burgersContactElement, py::arg("E1"), py::arg("eta1"),
        py::arg("E2"), py::arg("eta2"), py::arg("sum_radii_m"), py::arg("shear"));
  m.def("log10_shift_factor", &log10ShiftFactor, py::arg("form"), py::arg("coefficients"),
        py::arg("temperature_C"), py::arg("reference_temperature_C"));
  m.def("master_curve_log10_modulus", &masterCurveLog10Modulus, py::arg("sigmoid"), py::arg("form"),
        py::arg("coefficients"), py::arg("reference_temperature_C"), py::arg("frequency_Hz"),
        py::arg("temperature_C"));
  m.def("voids_geometry", &voidsGeometry, py::arg("layers"), py::arg("regions"), py::arg("shape"),
        py::arg("diameter_mm"), py::arg("length_mm"), py::arg("width_mm"), py::arg("height_mm"),
        py::arg("bottom_mm"));
  m.def("study_cases", &studyCases, py::arg("plan"));
}
