"""A study dies with its runs (issue 17): `kill -TERM` of a running `hmadem study` forwards the
signal to its `hmadem run` children and waits for them (exit 128 + 15, a message saying how to
resume), `kill -9` of the study still ends the children (PR_SET_PDEATHSIG), a second study on a
folder whose study is running is refused (exit 2, with --resume and with --force), a specimen
folder another process holds locked is never given a second writer, and `hmadem run` refuses a
folder another process writes. The specimens are tiny (2 × 2 grid of ~100 particles) but run long
enough (12 gyrations) to be caught running."""
import fcntl
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import Checks, run_command, write, write_study_base, write_study_plan  # noqa: E402

hmadem, source = sys.argv[1], sys.argv[2]
check = Checks("study_signals")
run = run_command

write_study_base(source, [("max_time_s = 1.0", "max_time_s = 0.3")])
write_study_plan(replicates=1, seed=7)



def alive(pid):
    """Running (a zombie that nobody reaped has ended)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def runs_into(folder):
    """Pids of the `hmadem run` processes writing under folder/specimens/."""
    marker = os.path.join(folder, "specimens") + "/"
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                args = f.read().decode(errors="replace").split("\0")
        except OSError:
            continue
        if "run" in args and any(a.startswith(marker) for a in args) and alive(int(entry)):
            pids.append(int(entry))
    return pids


def start_study(folder, *extra):
    return subprocess.Popen([hmadem, "study", "plan.toml", "-o", folder, "--jobs", "2", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for_runs(study, folder, count=2, timeout=120):
    deadline = time.time() + timeout
    while time.time() < deadline and study.poll() is None:
        pids = runs_into(folder)
        if len(pids) >= count:
            return pids
        time.sleep(0.05)
    return runs_into(folder)


def gone_within(pids, seconds):
    deadline = time.time() + seconds
    while time.time() < deadline and any(alive(p) for p in pids):
        time.sleep(0.05)
    return not any(alive(p) for p in pids)


# kill -TERM: forwarded, waited for, exit 143 with a resume hint; then --resume finishes the study.
term = os.path.abspath("term")
study = start_study(term)
children = wait_for_runs(study, term)
check(len(children) == 2, f"two specimen runs seen running ({children})")
study.send_signal(signal.SIGTERM)
out, err = study.communicate(timeout=120)
check(study.returncode == 128 + signal.SIGTERM, f"study stopped by SIGTERM exits 143 ({study.returncode}: {err[-600:]})")
check("stopped by SIGTERM" in err and "--resume" in err, f"says it stopped and how to go on: {err[-600:]}")
check(not any(alive(p) for p in children), f"no run outlives the study ({[p for p in children if alive(p)]})")
check(runs_into(term) == [], "no run writes into the study folder after it ended")
r = run(hmadem, "study", "plan.toml", "-o", term, "--resume", "--jobs", "2")
check(r.returncode == 0 and "4 of 4 specimens done" in r.stdout, f"--resume after SIGTERM finishes the study: {r.returncode} {r.stdout[-600:]} {r.stderr[-600:]}")

# kill -9: the study cannot forward anything, the kernel ends its runs (PR_SET_PDEATHSIG).
kill = os.path.abspath("kill9")
study = start_study(kill)
children = wait_for_runs(study, kill)
check(len(children) == 2, f"two specimen runs seen running before kill -9 ({children})")
study.kill()
study.communicate(timeout=60)
check(gone_within(children, 10), f"runs end within 10 s of kill -9 of their study ({[p for p in children if alive(p)]})")
check(runs_into(kill) == [], "no run left writing after kill -9")

# A second study on a running one's folder is refused, --resume or --force, and changes nothing.
busy = os.path.abspath("busy")
study = start_study(busy)
children = wait_for_runs(study, busy)
check(len(children) == 2, f"first study running ({children})")
for flag in ["--resume", "--force"]:
    r = run(hmadem, "study", "plan.toml", "-o", busy, flag, "--jobs", "2")
    check(r.returncode == 2 and "still running" in r.stderr and f"pid {study.pid}" in r.stderr,
          f"second study with {flag} refused naming the first ({r.returncode}: {r.stderr.strip()})")
check(all(alive(p) for p in children), "the first study's runs were left alone")
study.send_signal(signal.SIGTERM)
study.communicate(timeout=120)
check(gone_within(children, 10), "first study stopped with its runs")

# A specimen folder locked by another writer (an earlier run still dying, or one started by hand)
# is not touched: --resume refuses, names it, and leaves its files.
tmp = os.path.join(busy, "specimens", "1-1.tmp")
os.makedirs(tmp, exist_ok=True)
write(os.path.join(tmp, "marker.txt"), "still being written\n")
holder = open(os.path.join(tmp, ".hmadem.lock"), "a+")
fcntl.flock(holder, fcntl.LOCK_EX)
r = run(hmadem, "study", "plan.toml", "-o", busy, "--resume", "--jobs", "2")
check(r.returncode == 2 and "1-1.tmp" in r.stderr and "still being written" in r.stderr,
      f"--resume refuses a locked specimen folder ({r.returncode}: {r.stderr.strip()})")
check(os.path.isfile(os.path.join(tmp, "marker.txt")), "the locked folder's files are kept")
check(runs_into(busy) == [], "no run started beside the locked folder's writer")

# `hmadem run` into a locked folder: exit 2, nothing removed, even with --force.
r = run(hmadem, "run", "base.toml", "-o", tmp, "--force", "--set", "mix.cutoff_mm=9.5")
check(r.returncode == 2 and "being written by another" in r.stderr,
      f"run refuses a locked folder ({r.returncode}: {r.stderr.strip()})")
check(os.path.isfile(os.path.join(tmp, "marker.txt")), "run --force removed nothing from the locked folder")
fcntl.flock(holder, fcntl.LOCK_UN)
holder.close()

check.finish()
