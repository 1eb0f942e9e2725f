"""A small Superpave gyratory compaction from Python, notebook style: run it, plot the
compaction curve the way SGC software does, print the state at N_des.

    cmake --build --preset release          # builds build/release/python/hmadem
    PYTHONPATH=build/release/python python3 examples/python/sgc_curve.py [OUT]

It takes a minute or two on one core (examples/sgc-small.toml: a 100 mm mold, 4.75 mm cut-off).
Writes OUT/curve.png and OUT/report.html beside the run's own files (OUT: sgc-small-python)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files, no window
import matplotlib.pyplot as plt  # noqa: E402

import hmadem  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else "sgc-small-python"

# %% Run the scenario (force: replace the folder of an earlier run of this script).
run = hmadem.run(os.path.join(here, "..", "sgc-small.toml"), out, threads=1, force=True)
print(run)

# %% The compaction curve: %Gmm against gyrations on a log axis, N_ini, N_des, N_max marked.
curve, sgc = run.curve, run.summary["sgc"]
after_start = curve["cycle"] >= 1
fig, ax = plt.subplots(figsize=(7, 4.5))
ax.semilogx(curve["cycle"][after_start], curve["gmm_pct"][after_start], label="virtual specimen")
for name in ["n_ini", "n_des", "n_max"]:
    ax.axvline(sgc[name], linestyle="--", color="grey")
    ax.text(sgc[name], ax.get_ylim()[0], f" {name.replace('n_', 'N_')}", rotation=90, va="bottom")
ax.set_xlabel("gyrations")
ax.set_ylabel("%Gmm (from the height)")
ax.set_title(f"{os.path.basename(out)}: {run.summary['particles']} particles")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "curve.png"), dpi=120)

# %% The state at N_des, as the SGC printout gives it.
n_des = run.summary["n_des"]
print(f"N_des = {n_des['cycle']} gyrations: height {n_des['height_mm']:.2f} mm, "
      f"%Gmm {n_des['gmm_pct']:.2f}, air voids {n_des['air_voids_pct']:.2f} %")

# %% The page `hmadem report` writes, with the specimen's sections.
print("wrote", os.path.join(out, "curve.png"), "and", run.report())
