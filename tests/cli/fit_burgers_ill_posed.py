"""`hmadem fit-burgers` on valid but ill-posed input (issue 17, item 5). Three temperatures whose
shift is straight or bends the other way from WLF (log10 a_T = -0.12 (T - 20) - 0.0005 (T - 20)²
at 5, 20 and 35 °C under the founding document's mastic sigmoid) drive the default WLF fit to its
linear limit (C1, C2 of order 1e7, 1e8): the terminal gets no raw Ceres/glog line, a warning says
in words what happened and what to do, fit.json's master-curve standard errors are null with
standard_errors_available false, and Ceres' own messages are in solver.log. The same data with
--shift polynomial, and the measured mixture of examples/mastic/fd-mix-1.csv with WLF, are well
posed: no such warning, standard errors given."""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, run_command  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("fit_burgers_ill_posed")
RAW = ["WARNING: Logging before InitGoogleLogging", "covariance_impl.cc", "Covariance matrix is near rank deficient", ".cc:"]

delta, alpha, beta, gamma = 0.9, 3.1, -0.742, -0.406
with open("three.csv", "w") as f:
    f.write("temperature_C,frequency_Hz,dynamic_modulus_MPa\n")
    for t in [5, 20, 35]:
        d = t - 20
        log_at = -0.12 * d - 0.0005 * d * d
        for freq in [0.1, 0.5, 1, 5, 10, 25]:
            x = math.log10(freq) + log_at
            f.write(f"{t},{freq},{10 ** (delta + alpha / (1 + math.exp(beta + gamma * x))):.6g}\n")


def fit(data, out, *extra):
    r = run_command(hmadem, "fit-burgers", data, "--temperature-C", "130", "-o", out, "--force", *extra)
    text = r.stdout + r.stderr
    check(r.returncode == 0, f"{out}: exit 0 ({r.returncode}: {text[-600:]})")
    for raw in RAW:
        check(raw not in text, f"{out}: no raw library line '{raw}' on the terminal")
    path = os.path.join(out, "fit.json")
    return r, (json.load(open(path)) if os.path.isfile(path) else {})


# Ill-posed: WLF (the default with three temperatures) runs off to its linear limit.
r, j = fit("three.csv", "wlf")
m = j.get("master_curve", {})
c1, c2 = m.get("shift", {}).get("C1", 0), m.get("shift", {}).get("C2", 0)
check(c2 > 1e5 and c1 > 1e4, f"the data do drive WLF off (C1 {c1:.3g}, C2 {c2:.3g})")
check(abs(c1 / c2 - 0.12) < 0.01, f"... to the straight line of slope C1/C2 = {c1 / max(c2, 1e-300):.4f} ≈ 0.12")
check("linear limit" in r.stderr and "--shift polynomial" in r.stderr and "add test temperatures" in r.stderr,
      f"the warning says what happened and what to do: {r.stderr}")
check(any("linear limit" in w for w in j.get("warnings", [])), "fit.json's warnings carry it")
check(m.get("standard_errors_available") is False, "master curve: standard_errors_available false")
check(all(v is None for v in m.get("standard_errors", {"x": 0}).values()),
      f"master curve: every standard error null ({m.get('standard_errors')})")
check(j.get("solver_log") == "solver.log" and os.path.isfile("wlf/solver.log"), "Ceres' messages kept in solver.log")
if os.path.isfile("wlf/solver.log"):
    check("rank deficient" in open("wlf/solver.log").read(), "solver.log holds what Ceres said")

# Well posed: the same data with a polynomial shift; the measured mixture with WLF.
for data, out, extra in [("three.csv", "poly", ["--shift", "polynomial"]),
                         (os.path.join(source, "examples/mastic/fd-mix-1.csv"), "mixture", ["--reference-temperature-C", "21"])]:
    r, j = fit(data, out, *extra)
    m = j.get("master_curve", {})
    check("linear limit" not in r.stderr and "standard errors" not in r.stderr, f"{out}: no determinacy warning ({r.stderr.strip()})")
    check(m.get("standard_errors_available") is True, f"{out}: standard errors available")
    check(all(isinstance(v, float) for v in m.get("standard_errors", {}).values()) and m.get("standard_errors"),
          f"{out}: every standard error a number ({m.get('standard_errors')})")
    check(j.get("burgers", {}).get("standard_errors_available") is True, f"{out}: Burgers standard errors available")
    check(j.get("solver_log") is None or os.path.isfile(os.path.join(out, "solver.log")), f"{out}: solver_log names a file that exists")

check.finish()
