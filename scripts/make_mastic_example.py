#!/usr/bin/python3
"""Writes examples/mastic/superpave-mastic-synthetic.csv: SYNTHETIC dynamic modulus data of a
Superpave mastic in the founding document's test plan (section 3.5: 5, 20, 30 °C; 0.01, 0.1, 0.2,
0.5, 1, 2.5, 10, 20, 25 Hz), made from stated parameters with 2 % multiplicative Gaussian noise
(seed 2011). The master curve (eq. 3.23) and the Arrhenius shift are the program's own
(hmadem.MasterCurve of the Python module, the C++ of `hmadem fit-burgers`), not a copy.

    scripts/make_mastic_example.py [--out PATH]   (default examples/mastic/superpave-mastic-synthetic.csv)

Where the parameters come from (the document's own data are only figures, not numbers):
  * sigmoid at T_ref = 20 °C (eq. 3.23, log10 MPa, reduced frequency in Hz):
      delta = 0.90   lower asymptote 7.9 MPa, just under the 9.8 MPa plateau of the Burgers
                     curve of table 3.1 at 150 °C (1/(1/E1 + 1/E2));
      alpha = 3.10   upper asymptote 10^4.0 MPa = 10 GPa, a glassy fine-aggregate mastic (assumed);
      gamma = -0.406 the mean slope that the three table 3.1 Burgers curves (110/130/150 °C)
                     show between 0.01 and 25 Hz once written in the sigmoid's coordinates;
      beta = -0.742  puts |E*|(20 °C, 1 Hz) at 1 GPa (assumed).
  * Arrhenius shift, Ea = 142 kJ/mol: least-squares shift that moves that sigmoid onto the table
    3.1 curves at 110, 130 and 150 °C (a WLF form cannot: the table's implied log a_T grows faster
    than linearly with temperature, WLF slower).
So the data set is what a mastic obeying time–temperature superposition with table 3.1's
high-temperature behaviour would give in the 5–30 °C test plan. It is not measured data.
"""
import argparse
import os
import random

import hmadem_module

DELTA, ALPHA, BETA, GAMMA = 0.90, 3.10, -0.742, -0.406
T_REF_C, EA_KJ_PER_MOL = 20.0, 142.0
TEMPERATURES_C = [5.0, 20.0, 30.0]
FREQUENCIES_HZ = [0.01, 0.1, 0.2, 0.5, 1.0, 2.5, 10.0, 20.0, 25.0]
NOISE, SEED = 0.02, 2011


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "examples", "mastic",
                                                  "superpave-mastic-synthetic.csv"))
    path = ap.parse_args().out
    hmadem = hmadem_module.load()
    curve = hmadem.MasterCurve(DELTA, ALPHA, BETA, GAMMA, shift="arrhenius",
                               coefficients=[EA_KJ_PER_MOL], reference_temperature_C=T_REF_C)
    rng = random.Random(SEED)
    with open(path, "w", encoding="utf-8") as out:
        out.write("# SYNTHETIC data, not measured: made by scripts/make_mastic_example.py from a\n")
        out.write(f"# sigmoid delta={DELTA} alpha={ALPHA} beta={BETA} gamma={GAMMA} at {T_REF_C:g} C,\n")
        out.write(f"# Arrhenius shift Ea={EA_KJ_PER_MOL:g} kJ/mol, {NOISE * 100:g} % noise, seed {SEED}.\n")
        out.write("temperature_C,frequency_Hz,dynamic_modulus_MPa\n")
        for t in TEMPERATURES_C:
            for f in FREQUENCIES_HZ:
                modulus = curve.modulus_MPa(f, t) * (1.0 + NOISE * rng.gauss(0.0, 1.0))
                out.write(f"{t:g},{f:g},{modulus:.2f}\n")
    print(f"wrote {os.path.normpath(path)}")


if __name__ == "__main__":
    main()
