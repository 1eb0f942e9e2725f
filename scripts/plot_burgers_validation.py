#!/usr/bin/python3
"""Figures of docs/validation/burgers.md, made by running `hmadem verify-contact`.

  scripts/plot_burgers_validation.py [--hmadem PATH] [--out docs/validation] [--work DIR]

1. burgers_relaxation.png: the document's verification case (fig. 2.7/2.8: K_k = K_m = 1.2e8 N/m,
   C_k = C_m = 3e8 N·s/m, R = 1), simulated force against eq. 2.41.
2. burgers_creep.png: creep overlap under a constant force against eq. 3.5, document case and the
   Superpave 150 °C mastic of table 3.1 between two 2.36 mm aggregates (contact form K = E·D).
3. burgers_dynamic_modulus.png: |E*| and phase angle from sinusoidal loading at the document's
   test frequencies 0.01–25 Hz against eq. 3.16 and 3.13 (Superpave 150 °C, contact form).
Prints a Markdown table of the numbers for the page. verify.csv and summary.json are read, and
eq. 3.16 / 3.13 computed, by the hmadem Python module (the program's own readers and model).
"""

import argparse
import glob
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import hmadem_module  # noqa: E402

FREQUENCIES = [0.01, 0.1, 0.2, 0.5, 1.0, 2.5, 10.0, 20.0, 25.0]


hm = hmadem_module.load()

DOCUMENT = {"Km": 1.2e8, "Cm": 3e8, "Kk": 1.2e8, "Ck": 3e8}
# Table 3.1, Superpave, 150 °C: E1 19.960 MPa, η1 1030.856 MPa·s, E2 19.255 MPa, η2 3.717 MPa·s,
# in contact form between two 2.36 mm aggregates (D = R_a + R_b = 2.36 mm, appendix A2) as the
# contact law makes it.
D = 2.36e-3
SUPERPAVE = hm.burgers_contact_element(19.960, 1030.856, 19.255, 3.717, D)


def find_hmadem(root):
    found = sorted(glob.glob(os.path.join(root, "build", "*", "app", "hmadem")), key=os.path.getmtime)
    if not found:
        sys.exit("no build/*/app/hmadem: build first or pass --hmadem")
    return found[-1]


def verify(hmadem, work, name, test, params, *extra):
    out = os.path.join(work, name)
    cmd = [hmadem, "verify-contact", "--test", test, "-o", out, "--overwrite"]
    for key, value in params.items():
        cmd += ["--" + key, repr(value)]
    cmd += [str(e) for e in extra]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    c = hm.read_csv(os.path.join(out, "verify.csv"))
    rows = list(zip(c["time_s"].tolist(), c["simulated"].tolist(), c["analytic"].tolist()))
    return rows, hm.read_json(os.path.join(out, "summary.json"))


def dynamic(p, f):
    """|E*| (N/m) and phase (deg) of eq. 3.16 / 3.13 in contact form, from the program's own
    Burgers model (the Python module), not a second copy of the formula."""
    return hm.burgers_dynamic_modulus(p["Km"], p["Cm"], p["Kk"], p["Ck"], f)


def thin(rows, n):
    step = max(1, len(rows) // n)
    return rows[::step]


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--hmadem", default=None)
    ap.add_argument("--out", default=os.path.join(root, "docs", "validation"))
    ap.add_argument("--work", default=os.path.join(root, "build", "burgers-validation"))
    a = ap.parse_args()
    hmadem = a.hmadem or find_hmadem(root)
    os.makedirs(a.out, exist_ok=True)
    os.makedirs(a.work, exist_ok=True)
    table = []

    # 1. Relaxation, fig. 2.8.
    rows, s = verify(hmadem, a.work, "relaxation", "relaxation", DOCUMENT)
    table.append(("relaxation, fig. 2.7 case", "max relative error of force", f"{s['max_relative_error']:.2e}"))
    fig, (ax, axe) = plt.subplots(2, 1, figsize=(6, 5.5), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    t = [r[0] for r in rows]
    ax.plot(t, [r[2] / 1e3 for r in rows], "k-", lw=1.5, label="analytic, eq. 2.41")
    pts = thin(rows, 40)
    ax.plot([r[0] for r in pts], [r[1] / 1e3 for r in pts], "o", mfc="none", color="tab:red",
            label="hmadem, two particles through the engine")
    ax.set_ylabel("contact force (kN)")
    ax.set_title(f"Relaxation at overlap {s['overlap_m']:g} m (K = 1.2e8 N/m, C = 3e8 N·s/m)")
    ax.legend()
    ax.grid(alpha=0.3)
    axe.semilogy(t[1:], [abs(r[1] - r[2]) / r[2] for r in rows[1:]], "-", color="tab:red", lw=1)
    axe.set_xlabel("time (s)")
    axe.set_ylabel("relative error")
    axe.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "burgers_relaxation.png"), dpi=120)
    plt.close(fig)

    # 2. Creep.
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, (label, params, extra) in zip(
        axes,
        [("fig. 2.7 case, F = 1 kN", DOCUMENT, ["--force", 1000]),
         ("Superpave 150 °C, 2.36 mm pair, F = 0.05 N", SUPERPAVE, ["--force", 0.05, "--radius", 1.18e-3])]):
        rows, s = verify(hmadem, a.work, "creep-" + ("doc" if params is DOCUMENT else "superpave"), "creep",
                         params, *extra)
        table.append((f"creep, {label}", "max relative error of overlap", f"{s['max_relative_error']:.2e}"))
        ax.plot([r[0] for r in rows], [r[2] * 1e6 for r in rows], "k-", lw=1.5, label="analytic, eq. 3.5")
        # Markers evenly in time, plus denser ones over the fast Kelvin rise at the start.
        early = [r for r in rows if r[0] <= 10 * params["Ck"] / params["Kk"]]
        pts = sorted(set(thin(rows, 40) + thin(early, 15)))
        ax.plot([r[0] for r in pts], [r[1] * 1e6 for r in pts], "o", mfc="none", color="tab:blue",
                label="hmadem")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("overlap (µm)")
        ax.set_title(label)
        ax.legend()
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "burgers_creep.png"), dpi=120)
    plt.close(fig)

    # 3. Dynamic modulus and phase over the document's frequencies.
    sim = []
    for f in FREQUENCIES:
        _, s = verify(hmadem, a.work, f"sine-{f:g}", "sinusoid", SUPERPAVE, "--amplitude", 0.01, "--frequency", f,
                      "--radius", 1.18e-3)
        sim.append(s)
        table.append((f"sinusoid {f:g} Hz", "E* sim / analytic (N/m); phase sim / analytic (°)",
                      f"{s['stiffness_modulus_simulated']:.1f} / {s['stiffness_modulus_analytic']:.1f}; "
                      f"{s['phase_deg_simulated']:.3f} / {s['phase_deg_analytic']:.3f}"))
    fine = [10 ** (k / 20) for k in range(-45, 30)]
    fig, ax1 = plt.subplots(figsize=(6.5, 4.4))
    ax2 = ax1.twinx()
    ax1.loglog(fine, [dynamic(SUPERPAVE, f)[0] for f in fine], "k-", label="|E*|, eq. 3.16")
    ax1.loglog(FREQUENCIES, [s["stiffness_modulus_simulated"] for s in sim], "o", mfc="none", color="tab:red",
               label="|E*|, hmadem")
    ax2.semilogx(fine, [dynamic(SUPERPAVE, f)[1] for f in fine], "k--", label="phase, eq. 3.13")
    ax2.semilogx(FREQUENCIES, [s["phase_deg_simulated"] for s in sim], "s", mfc="none", color="tab:blue",
                 label="phase, hmadem")
    ax1.set_xlabel("frequency (Hz)")
    ax1.set_ylabel("|E*| contact form (N/m)")
    ax2.set_ylabel("phase angle (°)")
    ax1.set_title("Superpave 150 °C mastic, two 2.36 mm aggregates")
    h1, l1 = ax1.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    fig.legend(h1 + h2, l1 + l2, loc="lower center", ncol=4, fontsize=8)
    ax1.grid(alpha=0.3, which="both")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(os.path.join(a.out, "burgers_dynamic_modulus.png"), dpi=120)
    plt.close(fig)

    print("| run | quantity | value |\n|---|---|---|")
    for row in table:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
