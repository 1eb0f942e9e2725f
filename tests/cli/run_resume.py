"""Checkpoint and resume of `hmadem run` (issue 17): a small settle run and a small gyratory run
are killed with SIGKILL at three points each (the settle early, midway and late; the gyratory run
while it settles, while its platen is seated, and late in the gyration), the vibratory and
kneading cases of bench/determinism at two (midway and late in the compaction),
resumed with --resume after each kill, and the files they end with are compared byte for byte
with those of a run never stopped (and taking no checkpoints): curve.csv, specimen.csv,
snapshots/index.csv and the snapshot specimens (settle/ too), summary.json apart from its wall
times. Then the refusals, each with exit code 2, a message, and nothing written: a --set that
differs, a scenario file changed, a corrupted, truncated or foreign checkpoint, a folder whose run
finished, and a bad checkpoint_interval_s."""
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import (Checks, folder_state, run_command, small_settle_scenario,  # noqa: E402
                         small_sgc_scenario, SMALL_SUPERPAVE, TIME_FACTOR, write, copy_example_mix)

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("run_resume")
FAST = "output.checkpoint_interval_s=0.02"  # a checkpoint every 20 ms of wall time

SETTLE = small_settle_scenario(kinetic_energy_ratio=1e-9, record_interval_s=0.01,
                               snapshot_interval_s=0.1)

# Wall-clock keys of summary.json: the only ones a resumed run may differ in.
WALL_KEYS = {"wall_seconds", "particle_steps_per_second"}


def rows(path):
    try:
        with open(path) as f:
            return max(0, sum(1 for _ in f) - 1)
    except FileNotFoundError:
        return 0


def run(*args):
    return run_command(hmadem, *args)


def start(scenario, out, *extra):
    started = time.time()
    process = subprocess.Popen([hmadem, "run", scenario, "-o", out, "--threads", "1", "--set", FAST,
                                *extra], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    process.started = started
    return process


def kill_when(process, out, ready, what):
    """SIGKILL once `ready()` holds and this process has written a checkpoint (a resumed run killed
    before its first one would resume from the older one, whose log lacks this resume's line);
    False when the run ended first."""
    deadline = time.time() + 300 * TIME_FACTOR
    while time.time() < deadline:
        if process.poll() is not None:
            check(False, f"{what}: the run ended before the kill point ({process.returncode})")
            return False
        checkpoint = os.path.join(out, "checkpoint.bin")
        if ready() and os.path.exists(checkpoint) and os.path.getmtime(checkpoint) > process.started:
            process.send_signal(signal.SIGKILL)
            process.wait()
            return True
        time.sleep(0.005)
    process.kill()
    check(False, f"{what}: the kill point was not reached in {300 * TIME_FACTOR:g} s")
    return False


def compared_files(folder):
    names = [n for n in ["curve.csv", "specimen.csv", "snapshots/index.csv"]
             if os.path.exists(os.path.join(folder, n))]
    names += [os.path.relpath(p, folder) for p in glob.glob(os.path.join(folder, "snapshots/specimen_*.csv"))]
    if os.path.isdir(os.path.join(folder, "settle")):
        names += ["settle/" + n for n in compared_files(os.path.join(folder, "settle"))]
    return sorted(names)


def summary_without_wall(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    return {k: v for k, v in summary.items() if k not in WALL_KEYS}


def compare(reference, resumed, what):
    ref_files, res_files = compared_files(reference), compared_files(resumed)
    check(ref_files == res_files, f"{what}: the same files ({len(ref_files)} vs {len(res_files)})")
    for name in ref_files:
        with open(os.path.join(reference, name), "rb") as a, open(os.path.join(resumed, name), "rb") as b:
            check(a.read() == b.read(), f"{what}: {name} identical, byte for byte")
    check(summary_without_wall(reference) == summary_without_wall(resumed),
          f"{what}: summary.json identical apart from wall times")
    check(not os.path.exists(os.path.join(resumed, "checkpoint.bin")),
          f"{what}: the finished run removed its checkpoint")


def kill_and_resume(scenario, out, points, what):
    """Runs `scenario` into `out`, killing it at each of `points` (name, ready) and resuming."""
    shutil.rmtree(out, ignore_errors=True)
    process = start(scenario, out)
    for name, ready in points:
        if not kill_when(process, out, ready, f"{what}, {name}"):
            return False
        process = start(scenario, out, "--resume")
    _, err = process.communicate(timeout=300 * TIME_FACTOR)
    check(process.returncode == 0, f"{what}: the last resume ends with 0 ({process.returncode}: {err})")
    with open(os.path.join(out, "log.txt")) as f:
        log = f.read()
    check(log.count("resumed from step ") == len(points),
          f"{what}: log.txt says 'resumed from step S (t = ...)' once a resume")
    return process.returncode == 0


def refused(args, folder, words, what):
    before = folder_state(folder)
    r = run("run", *args)
    check(r.returncode == 2, f"{what}: exit code 2 (got {r.returncode}: {r.stderr.strip()})")
    check(all(w in r.stderr for w in words), f"{what}: the message says {words} ({r.stderr.strip()})")
    check(folder_state(folder) == before, f"{what}: nothing in the folder written or removed")


# --- settle: never stopped, then killed three times -------------------------------------------
settle = write("settle.toml", SETTLE)
r = run("run", settle, "-o", "settle-ref", "--threads", "1", "--set", "output.checkpoint_interval_s=0")
check(r.returncode == 0, f"settle reference exits 0 ({r.stderr})")
total = rows("settle-ref/curve.csv")
check(total >= 30, f"the settle reference has rows ({total})")
points = [(f"{int(100 * f)} % of the rows", lambda f=f: rows("settle-out/curve.csv") >= f * total)
          for f in (0.15, 0.5, 0.85)]
if kill_and_resume(settle, "settle-out", points, "settle"):
    compare("settle-ref", "settle-out", "settle")

# --- sgc: while settling, while seating or starting to gyrate, late in the gyration -----------
copy_example_mix(source)
sgc = write("sgc.toml", small_sgc_scenario(5, 6, 2, 4, 6, snapshot_gyrations=[0, 3, 6],
                                         mix=SMALL_SUPERPAVE))
r = run("run", sgc, "-o", "sgc-ref", "--threads", "1", "--set", "output.checkpoint_interval_s=0")
check(r.returncode == 0, f"sgc reference exits 0 ({r.stderr})")
settle_rows = rows("sgc-ref/settle/curve.csv")


def seating():
    """The settle has ended (its last log line) and a checkpoint was written since: the platen is
    being seated (preload) or the gyration has just begun."""
    try:
        with open("sgc-out/settle/log.txt") as f:
            text = f.read()
    except FileNotFoundError:
        return False
    if "settle: at rest" not in text and "settle did not reach" not in text:
        return False
    seated = seating.__dict__.setdefault("since", time.time())
    return os.path.getmtime("sgc-out/checkpoint.bin") > seated


points = [("while settling", lambda: rows("sgc-out/settle/curve.csv") >= settle_rows // 2),
          ("while seating the platen", seating),
          ("late in the gyration", lambda: rows("sgc-out/curve.csv") >= 5)]
if kill_and_resume(sgc, "sgc-out", points, "sgc"):
    compare("sgc-ref", "sgc-out", "sgc")
    with open("sgc-out/log.txt") as f:
        stages = [line.rsplit("stage ", 1)[1].strip() for line in f if "resumed from step" in line]
    print("sgc resumed in stages:", stages)
    check(stages[0] == "settle" and stages[-1] == "gyrate",
          f"sgc resumed while settling and while gyrating ({stages})")

# A mix file edited since the run started is refused as well.
shutil.rmtree("sgc-stopped", ignore_errors=True)
process = start(sgc, "sgc-stopped")
kill_when(process, "sgc-stopped", lambda: rows("sgc-stopped/settle/curve.csv") >= 2, "mix refusal")
with open("mix.toml") as f:
    mix = f.read()
write("mix.toml", mix + "# edited\n")
refused([sgc, "-o", "sgc-stopped", "--resume", "--set", FAST], "sgc-stopped",
        ["the file mix.toml (mix.file) changed"], "a mix file edited")
write("mix.toml", mix)

# So is a clump template edited since the run started (the checkpoint holds every input file).
with open(os.path.join(source, "examples/clumps/angular-4.csv")) as f:
    clump = f.read()
write("clump.csv", clump)
CLUMPS = ["--set", 'particles.shape="file"', "--set", 'particles.shape_file="clump.csv"']
shutil.rmtree("clump-stopped", ignore_errors=True)
process = start(settle, "clump-stopped", *CLUMPS)
kill_when(process, "clump-stopped", lambda: rows("clump-stopped/curve.csv") >= 2, "clump refusal")
write("clump.csv", clump.replace("4.5,0.5,0.0,3.2", "4.5,0.5,0.0,3.1"))
refused([settle, "-o", "clump-stopped", "--resume", "--set", FAST, *CLUMPS], "clump-stopped",
        ["the file clump.csv (particles.shape_file) changed"], "a clump template edited")

# --- vibratory and kneading (the determinism benchmark's cases): midway and late ------------
for case in ["vibratory", "kneading"]:
    copy_example_mix(source, "sma-19", "mix-sma.toml")
    # Shortened (a shorter settle and compaction) to keep the test within a minute.
    with open(os.path.join(source, f"bench/determinism/{case}.toml")) as f:
        text = f.read()
    for old, new in [("max_time_s = 0.4", "max_time_s = 0.2"), ("time_s = 0.25", "time_s = 0.15"),
                     ("passes = 4", "passes = 3")]:
        text = text.replace(old, new)
    write(f"{case}.toml", text)
    r = run("run", f"{case}.toml", "-o", f"{case}-ref", "--threads", "1", "--set",
            "output.checkpoint_interval_s=0")
    check(r.returncode == 0, f"{case} reference exits 0 ({r.stderr})")
    total = rows(f"{case}-ref/curve.csv")
    points = [("midway", lambda c=case, t=total: rows(f"{c}-out/curve.csv") >= max(1, t // 2)),
              ("late", lambda c=case, t=total: rows(f"{c}-out/curve.csv") >= t - 1)]
    if kill_and_resume(f"{case}.toml", f"{case}-out", points, case):
        compare(f"{case}-ref", f"{case}-out", case)

# --- refusals: exit 2, a message, nothing written ---------------------------------------------
shutil.rmtree("stopped", ignore_errors=True)
process = start(settle, "stopped")
kill_when(process, "stopped", lambda: rows("stopped/curve.csv") >= 5, "refusals")
refused([settle, "-o", "stopped", "--resume", "--set", FAST, "--set", "settle.max_time_s=0.5"],
        "stopped", ["--set settle.max_time_s=0.5", "another scenario"], "a --set added")
refused([settle, "-o", "stopped", "--resume"], "stopped", [f"--set {FAST}", "not now"],
        "a --set left out")
changed = write("changed.toml", SETTLE.replace("seed = 3", "seed = 4"))
shutil.copy(changed, "settle-changed.toml")
refused(["settle-changed.toml", "-o", "stopped", "--resume", "--set", FAST], "stopped",
        ["changed since the run started", "seed = 3"], "a scenario edited")
refused([settle, "-o", "stopped", "--resume", "--set", FAST, "--force"], "stopped", ["--force"],
        "--resume with --force")
with open("stopped/checkpoint.bin", "rb") as f:
    good = f.read()
damaged = bytearray(good)
damaged[len(damaged) // 2] ^= 0x40
for name, data, words in [("corrupted", bytes(damaged), ["checkpoint.bin", "corrupted"]),
                          ("truncated", good[: len(good) - 100], ["checkpoint.bin", "truncated"]),
                          ("foreign", b"PK\x03\x04 not a checkpoint" * 10, ["not an hmadem checkpoint"]),
                          ("of another version", good[:8] + b"\x63\x00\x00\x00" + good[12:],
                           ["format version 99"])]:
    with open("stopped/checkpoint.bin", "wb") as f:
        f.write(data)
    refused([settle, "-o", "stopped", "--resume", "--set", FAST], "stopped", words, f"a {name} checkpoint")
with open("stopped/checkpoint.bin", "wb") as f:
    f.write(good)
refused([settle, "-o", "settle-ref", "--resume"], "settle-ref", ["no checkpoint"],
        "a finished run")
refused([settle, "-o", "fresh", "--set", "output.checkpoint_interval_s=-1"], ".",
        ["output.checkpoint_interval_s"], "a negative checkpoint interval")
check(not os.path.exists("fresh"), "a bad interval makes no folder")
# The good checkpoint still resumes to the same end.
r = run("run", settle, "-o", "stopped", "--resume", "--threads", "1", "--set", FAST)
check(r.returncode == 0, f"the stopped run resumes after the refusals ({r.stderr})")
if r.returncode == 0:
    compare("settle-ref", "stopped", "settle after the refusals")

check.finish()
