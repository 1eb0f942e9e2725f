"""What the command-line tests (tests/cli/*.py) share: a counter of named checks that reports the
failed ones and sets the exit code, writing an input file, and running a command."""
import subprocess
import sys


class Checks:
    """`check(condition, what)` counts a check and prints FAIL: what when it does not hold;
    `check.finish()` prints the tally and exits 1 if any failed."""

    def __init__(self, name):
        self.name = name
        self.count = 0
        self.failures = []

    def __call__(self, condition, what):
        self.count += 1
        if not condition:
            self.failures.append(what)
            print("FAIL:", what)

    def finish(self):
        print(f"{self.name}: {self.count - len(self.failures)} of {self.count} checks passed")
        sys.exit(1 if self.failures else 0)


def write(name, text):
    with open(name, "w") as f:
        f.write(text)
    return name


def run_command(*args, env=None, timeout=600):
    return subprocess.run([*args], capture_output=True, text=True, timeout=timeout, env=env)
