"""The formulas of the C++ that scripts would otherwise retype (issue 19), computed by the C++
that owns them: the sigmoidal master curve and its temperature shifts (eq. 3.23 and 3.22 of the
founding document, as `hmadem fit-burgers` fits them), the layers and regions of `hmadem voids`
(chapter 7: regions of equal area, boundaries at R·sqrt(k/K)) and the specimens of a study plan
(`hmadem study`: rows or grid × replicates, seeds, --set overrides), and the protocol tables
scripts need to choose their runs (table 5.1's vibration forces, table 6.1's APA periods)."""
import os

import numpy as np

from . import _core

# fit.json's names of each shift form's coefficients, in the C++'s order.
SHIFT_COEFFICIENTS = {
    "none": (),
    "wlf": ("C1", "C2"),
    "arrhenius": ("activation_energy_kJ_per_mol",),
    "polynomial": ("a1", "a2"),
}


def _elementwise(function, *arguments):
    """A float for scalar arguments, a numpy array (broadcast) for arrays."""
    if all(np.ndim(a) == 0 for a in arguments):
        return function(*(float(a) for a in arguments))
    return np.vectorize(function, otypes=[float])(*arguments)


def log10_shift_factor(shift, coefficients, temperature_C, reference_temperature_C=20.0):
    """log10 a_T at temperature_C (°C) of the shift `shift` ("none", "wlf": C1, C2; "arrhenius":
    Ea in kJ/mol; "polynomial": a1[, a2]), as the fitter and fit.json compute it (eq. 3.22);
    log10 a_T(T_ref) = 0. Arrays of temperatures give an array."""
    c = [float(x) for x in coefficients]
    return _elementwise(lambda t: _core.log10_shift_factor(shift, c, t, float(reference_temperature_C)),
                        temperature_C)


class MasterCurve:
    """The sigmoidal master curve of `hmadem fit-burgers` (eq. 3.23 in reduced frequency):
    log10|E*| [MPa] = delta + alpha / (1 + exp(beta + gamma · log10 f_r)), f_r = f · a_T(T).
    MasterCurve.from_fit(fit) takes fit.json's (or hmadem.fit_burgers's) master curve."""

    def __init__(self, delta, alpha, beta, gamma, shift="none", coefficients=(),
                 reference_temperature_C=20.0):
        self.sigmoid = [float(delta), float(alpha), float(beta), float(gamma)]
        self.shift = shift
        self.coefficients = [float(c) for c in coefficients]
        self.reference_temperature_C = float(reference_temperature_C)
        # Checks the shift's name and coefficient count now, with the C++'s message.
        _core.log10_shift_factor(shift, self.coefficients, self.reference_temperature_C,
                                 self.reference_temperature_C)

    @classmethod
    def from_fit(cls, fit):
        m = fit.get("master_curve", fit)
        form = m["shift"]["form"]
        names = [n for n in SHIFT_COEFFICIENTS[form] if n in m["shift"]]
        return cls(m["delta"], m["alpha"], m["beta"], m["gamma"], shift=form,
                   coefficients=[m["shift"][n] for n in names],
                   reference_temperature_C=m["reference_temperature_C"])

    def log10_shift(self, temperature_C):
        """log10 a_T (eq. 3.22)."""
        return log10_shift_factor(self.shift, self.coefficients, temperature_C,
                                  self.reference_temperature_C)

    def log10_modulus_MPa(self, frequency_Hz, temperature_C):
        """log10 |E*| in MPa at frequency_Hz and temperature_C (scalars or arrays)."""
        def one(f, t):
            return _core.master_curve_log10_modulus(self.sigmoid, self.shift, self.coefficients,
                                                    self.reference_temperature_C, f, t)
        return _elementwise(one, frequency_Hz, temperature_C)

    def modulus_MPa(self, frequency_Hz, temperature_C):
        """|E*| in MPa."""
        return 10.0 ** self.log10_modulus_MPa(frequency_Hz, temperature_C)

    def __repr__(self):
        return (f"MasterCurve(sigmoid={self.sigmoid}, shift={self.shift!r}, "
                f"coefficients={self.coefficients}, T_ref={self.reference_temperature_C:g} °C)")


def voids_geometry(layers=10, regions=6, shape="cylinder", diameter_mm=2.0, length_mm=0.0,
                   width_mm=0.0, height_mm=1.0, bottom_mm=0.0):
    """The layers (bottom first) and regions (centre first) `hmadem voids` measures in, from its
    own C++: {"layers": [{lower_mm, upper_mm, volume_mm3}], "regions": [{lower_mm, upper_mm,
    volume_mm3} (+ lower_y_mm, upper_y_mm for a box)]}. A cylinder region spans radii, a box
    region lies between nested rectangles (half-lengths along x, half-widths along y). The
    defaults are a unit specimen: radius 1, height 1."""
    return _core.voids_geometry(int(layers), int(regions), shape, float(diameter_mm),
                                float(length_mm), float(width_mm), float(height_mm),
                                float(bottom_mm))


def voids_profile_positions(layers=10, regions=6):
    """Where voids.svg draws the profiles: each layer's mid-height over the specimen height (0
    bottom, 1 top) and each region's mid-boundary over the outer boundary (0 centre, 1 wall)."""
    g = voids_geometry(layers, regions)
    z = np.array([0.5 * (p["lower_mm"] + p["upper_mm"]) for p in g["layers"]])
    outer = g["regions"][-1]["upper_mm"]
    rho = np.array([0.5 * (p["lower_mm"] + p["upper_mm"]) / outer for p in g["regions"]])
    return z, rho


def study_cases(plan):
    """The specimens `hmadem study PLAN` runs, in its order: dicts with number (0-based), name
    (the folder, "<row>-<replicate>"), row, replicate, seed, base_scenario, overrides (the
    `--set key=value` list each run gets, scenario.seed last), levels (factor → label) and codes
    (factor → number in the correlations). Bad plans raise InputError as the command does."""
    return _core.study_cases(os.fspath(plan))


def vibration_force_N(eccentric_setting=3, vibrators=None):
    """F_vib (N) on the vibratory compactor's head at an eccentric setting 1…6: table 5.1's force
    of one vibrator times the vibrators (default: the [vibratory] default, 2), as a run computes
    it when the scenario gives no vibration_force_N."""
    return _core.vibration_force_N(int(eccentric_setting), 0 if vibrators is None else int(vibrators))


def apa_cycle_period_s(speed_setting=30):
    """Seconds per APA cycle (a forward and a backward pass) at speed setting 10…50 (table 6.1)."""
    return _core.apa_cycle_period_s(int(speed_setting))


def burgers_contact_element(E1_MPa, eta1_MPa_s, E2_MPa, eta2_MPa_s, sum_radii_m, shear=False):
    """The contact form of a Burgers mastic (table 3.1 units) between two spheres with
    R_a + R_b = sum_radii_m, as the contact law applies it: {"Km", "Cm", "Kk", "Ck"} in N/m and
    N·s/m, the continuum parameters times D (appendix A2); shear=True divides by 2(1 + ν)."""
    return _core.burgers_contact_element(float(E1_MPa), float(eta1_MPa_s), float(E2_MPa),
                                         float(eta2_MPa_s), float(sum_radii_m), bool(shear))
