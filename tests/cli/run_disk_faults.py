"""Faults on disk beyond a file size limit (issue 17, item 4; run_disk_full.py has the limit):

- the output folder deleted while the run goes: exit 1 at the next curve row with a message that
  names the folder and says the files went with it (before, the run went on writing into files
  nobody could read and died at its next snapshot, saying the files were "kept whole");
- the folder moved while the run goes: the same exit 1, the moved folder keeps a whole
  checkpoint, and `--resume -o NEW` ends with the files, byte for byte, of a run never stopped;
- a file system that fills up (a tmpfs of a few hundred kilobytes, mounted in a user and mount
  namespace of this test's own, `unshare -Urm`): exit 1 naming "No space left on device", the
  previous checkpoint whole, every curve row whole, and `--resume` once the file system is made
  larger ends with the same files as the run never stopped;
- folders that cannot be written (the same tmpfs remounted read-only: tests run as root, for whom
  permission bits forbid nothing): `--resume` of the stopped run before there is room, `-o` a new
  folder and `-o` an empty one each exit 2 before any work, naming the folder and "Read-only
  file system", and nothing is written or changed. Where the kernel refuses the namespace (some
  containers), those parts say "skipped" and the rest still runs."""
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from cli_support import (Checks, folder_state, run_command, small_settle_scenario,  # noqa: E402
                         write)

FAST = "output.checkpoint_interval_s=0.02"
LONGER = "settle.max_time_s=1.0"  # long enough to be caught running
COMPARED = ["curve.csv", "specimen.csv", "snapshots/index.csv"]


def same_files(check, ref, other, what):
    for name in COMPARED:
        with open(os.path.join(ref, name), "rb") as a, open(os.path.join(other, name), "rb") as b:
            check(a.read() == b.read(), f"{what}: {name} identical to the run never stopped")


def rows_whole(check, path, what):
    with open(path) as f:
        lines = f.read().split("\n")
    width = len(lines[0].split(","))
    check(lines[-1] == "" and all(len(line.split(",")) == width for line in lines[:-1]),
          f"{what}: every row of {path} is whole")


def start(hmadem, scenario, out):
    return subprocess.Popen([hmadem, "run", scenario, "-o", out, "--threads", "1", "--set", FAST,
                             "--set", LONGER], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)


def wait_for_rows(path, rows, proc):
    """Waits until `path` has `rows` lines, or the process ended; returns whether it got there."""
    while proc.poll() is None:
        try:
            with open(path) as f:
                if f.read().count("\n") >= rows:
                    return True
        except OSError:
            pass
        time.sleep(0.005)
    return False


def full_disk(hmadem, scenario, ref, size):
    """Run inside `unshare -Urm`: a tmpfs of `size` bytes fills up under the run."""
    check = Checks("run_disk_faults (full file system)")
    os.makedirs("fs", exist_ok=True)
    subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", "fs"], check=True)
    r = subprocess.run([hmadem, "run", scenario, "-o", "fs/out", "--threads", "1", "--set", FAST,
                        "--set", LONGER], capture_output=True, text=True)
    check(r.returncode == 1, f"a full file system: exit code 1 ({r.returncode}: {r.stderr[-300:]})")
    check("No space left on device" in r.stderr and "--resume" in r.stderr,
          f"the message says the disk is full and how to go on ({r.stderr.strip()[-300:]})")
    check("internal failure" not in r.stderr, "no internal failure")
    check(os.path.isfile("fs/out/checkpoint.bin"), "the previous checkpoint is kept")
    rows_whole(check, "fs/out/curve.csv", "full file system")
    # Read-only before there is room: the stopped run cannot be resumed there, and is not touched.
    stopped = folder_state("fs/out")
    subprocess.run(["mount", "-o", "remount,ro", "fs"], check=True)
    read_only_refused(check, hmadem, scenario, "fs/out",
                      ["--resume", "--set", FAST, "--set", LONGER], "fs/out")
    check(folder_state("fs/out") == stopped, "read-only: the stopped run's files untouched")
    subprocess.run(["mount", "-o", "remount,rw,size=64m", "fs"], check=True)
    r = run_command(hmadem, "run", scenario, "-o", "fs/out", "--resume", "--threads", "1", "--set",
                    FAST, "--set", LONGER)
    check(r.returncode == 0, f"--resume with room ends with 0 ({r.stderr.strip()[-300:]})")
    same_files(check, ref, "fs/out", "full file system, resumed")
    read_only(check, hmadem, scenario)
    check.finish()


def read_only_refused(check, hmadem, scenario, out, extra, says):
    r = subprocess.run([hmadem, "run", scenario, "-o", out, "--threads", "1", *extra],
                       capture_output=True, text=True)
    what = f"read-only -o {out} {' '.join(extra)}".strip()
    check(r.returncode == 2, f"{what}: exit code 2 ({r.returncode}: {r.stderr[-300:]})")
    check("Read-only file system" in r.stderr and says in r.stderr,
          f"{what}: the message names the folder and the cause ({r.stderr.strip()[-300:]})")


def read_only(check, hmadem, scenario):
    """The file system remounted read-only once more: a new folder and an empty one cannot be
    written. Exit 2 before any work, naming the folder, and nothing written."""
    os.makedirs("fs/empty", exist_ok=True)
    subprocess.run(["mount", "-o", "remount,ro", "fs"], check=True)
    read_only_refused(check, hmadem, scenario, "fs/new", [], "cannot create output folder")
    read_only_refused(check, hmadem, scenario, "fs/empty", [], "cannot create the lock file")
    check(os.listdir("fs/empty") == [], "read-only: nothing written into the empty folder")


def main():
    hmadem, source = sys.argv[1], sys.argv[2]
    scenario = write("settle.toml", small_settle_scenario(kinetic_energy_ratio=1e-9,
                                                          record_interval_s=0.01,
                                                          snapshot_interval_s=0.1))
    if len(sys.argv) > 3:  # the full-disk part, in its own namespaces
        full_disk(hmadem, scenario, sys.argv[3], int(sys.argv[4]))
        return
    check = Checks("run_disk_faults")

    # A run never stopped; the folder's peak size and its size at the first checkpoint, polled.
    p = start(hmadem, scenario, "ref")
    first, peak = 0, 0
    while p.poll() is None:
        try:
            names = [os.path.join(d, n) for d, _, files in os.walk("ref") for n in files]
            used = sum(os.path.getsize(n) for n in names if os.path.exists(n))
            peak = max(peak, used)
            if not first and os.path.exists("ref/checkpoint.bin"):
                first = used
        except OSError:
            pass
        time.sleep(0.002)
    check(p.returncode == 0, f"the run never stopped ends with 0 ({p.returncode})")
    check(0 < first < peak, f"its folder grows after the first checkpoint ({first} < {peak} B)")

    # Deleted while it runs.
    p = start(hmadem, scenario, "gone")
    check(wait_for_rows("gone/curve.csv", 10, p), "the run to delete got to its 10th row")
    shutil.rmtree("gone", ignore_errors=True)
    deleted = time.monotonic()
    stderr = p.communicate()[1]
    check(p.returncode == 1, f"a deleted folder: exit code 1 ({p.returncode}: {stderr[-300:]})")
    check("the output folder gone" in stderr and "deleted or moved" in stderr and
          "kept whole" not in stderr, f"the message names the folder ({stderr.strip()[-300:]})")
    check(time.monotonic() - deleted < 10.0, "it stops at once, not at the end of the run")

    # Moved while it runs, then resumed in its new place.
    shutil.rmtree("moved", ignore_errors=True)
    p = start(hmadem, scenario, "here")
    check(wait_for_rows("here/curve.csv", 30, p), "the run to move got to its 30th row")
    os.rename("here", "moved")
    stderr = p.communicate()[1]
    check(p.returncode == 1, f"a moved folder: exit code 1 ({p.returncode}: {stderr[-300:]})")
    check("the output folder here" in stderr and "deleted or moved" in stderr,
          f"the message names the folder ({stderr.strip()[-300:]})")
    check(os.path.isfile("moved/checkpoint.bin"), "the moved folder keeps its checkpoint")
    rows_whole(check, "moved/curve.csv", "moved")
    r = run_command(hmadem, "run", scenario, "-o", "moved", "--resume", "--threads", "1", "--set",
                    FAST, "--set", LONGER)
    check(r.returncode == 0, f"--resume -o moved ends with 0 ({r.stderr.strip()[-300:]})")
    same_files(check, "ref", "moved", "moved, resumed")

    # A file system that fills up: room for the first checkpoint, not for the peak.
    size = ((first + peak) // 2 // 4096 + 1) * 4096
    probe = subprocess.run(["unshare", "-Urm", "true"], capture_output=True)
    if probe.returncode != 0:
        print(f"run_disk_faults: full file system skipped: this kernel refuses a user namespace "
              f"({probe.stderr.decode().strip()[:200]})")
    else:
        r = subprocess.run(["unshare", "-Urm", sys.executable, os.path.abspath(__file__), hmadem,
                            source, os.path.abspath("ref"), str(size)])
        check(r.returncode == 0, f"the full file system part passes ({r.returncode}; above)")
    check.finish()


main()
