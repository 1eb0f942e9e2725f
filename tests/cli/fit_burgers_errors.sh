#!/usr/bin/env bash
# Bad input to `hmadem fit-burgers` (issue 9, item 5): each case must exit with code 2 and a
# message that names the file and the column (or the flag) at fault; a far extrapolation is a
# warning, not an error. $1 = hmadem binary, $2 = source dir; runs in a scratch folder.
set -u
HMADEM="$1"
failures=0

# expect_error NAME PATTERN... -- ARGS: exit code 2 and every PATTERN in stderr.
expect_error() {
  local name="$1"; shift
  local patterns=()
  while [ "$1" != "--" ]; do patterns+=("$1"); shift; done
  shift
  local err rc
  err=$("$HMADEM" fit-burgers "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 2 ]; then
    echo "FAIL $name: exit code $rc, expected 2 ($err)"; failures=$((failures + 1)); return
  fi
  for p in "${patterns[@]}"; do
    if ! grep -qF -- "$p" <<<"$err"; then
      echo "FAIL $name: message lacks '$p': $err"; failures=$((failures + 1)); return
    fi
  done
  echo "ok   $name: $err"
}

header="temperature_C,frequency_Hz,dynamic_modulus_MPa"
# A valid 3-temperature data set (27 rows) from a known sigmoid with a polynomial shift.
python3 - <<'PY' > good.csv
import math
print("temperature_C,frequency_Hz,dynamic_modulus_MPa")
for t in (5, 20, 30):
    for f in (0.01, 0.1, 0.2, 0.5, 1, 2.5, 10, 20, 25):
        x = math.log10(f) - 0.12 * (t - 20) + 6e-4 * (t - 20) ** 2
        print(f"{t},{f},{10 ** (0.5 + 3 / (1 + math.exp(-0.8 - 0.55 * x))):.3f}")
PY
good() { cat good.csv; }

{ good | head -5; echo "5,1,-3.0"; good | tail -n +6; } > negative.csv
expect_error "non-positive modulus" "negative.csv:6" "dynamic_modulus_MPa" "> 0 MPa" -- \
  negative.csv --temperature-C 20 -o out1

{ good | head -3; echo "5,0,120"; good | tail -n +4; } > zero-frequency.csv
expect_error "zero frequency" "zero-frequency.csv:4" "frequency_Hz" -- \
  zero-frequency.csv --temperature-C 20 -o out2

good | sed 's/dynamic_modulus_MPa/modulus/' > missing.csv
expect_error "missing column" "missing.csv" "dynamic_modulus_MPa" "column missing" -- \
  missing.csv --temperature-C 20 -o out3

{ good | head -8; echo "20,1,abc"; } > text.csv
expect_error "not a number" "text.csv:9" "dynamic_modulus_MPa" "abc" -- \
  text.csv --temperature-C 20 -o out4

{ echo "$header"; echo "5,1,100"; echo "20,1,50"; echo "30,1,20"; echo "30,10,40"; } > few.csv
expect_error "fewer points than parameters" "few.csv" "at least 7 data points" -- \
  few.csv --temperature-C 20 --shift wlf -o out5

{ good | head -10; } > single.csv
expect_error "shift with a single temperature" "single.csv" "single temperature" "--shift" -- \
  single.csv --temperature-C 5 --shift arrhenius -o out6
expect_error "single temperature, other target" "--temperature-C" "single temperature" -- \
  single.csv --temperature-C 150 -o out7

expect_error "bad window" "--frequency-window-Hz" -- \
  good.csv --temperature-C 20 --frequency-window-Hz 10 1 -o out8
expect_error "unknown shift" "--shift" -- good.csv --temperature-C 20 --shift magic -o out9
expect_error "missing file" "nothing.csv" "cannot open" -- nothing.csv --temperature-C 20 -o out10

{ echo "temperature_C,frequency_Hz,dynamic_modulus_MPa,phase_angle_deg"; good | tail -n +2 | sed 's/$/,95/'; } > phase.csv
expect_error "phase angle out of range" "phase.csv:2" "phase_angle_deg" -- \
  phase.csv --temperature-C 20 -o out11

# A target far outside the data is a warning that states the extrapolation; exit 0.
err=$("$HMADEM" fit-burgers good.csv --temperature-C 150 -o far 2>&1 >/dev/null); rc=$?
if [ "$rc" -ne 0 ] || ! grep -q "warning: target temperature 150 °C is outside the tested 5–30 °C" <<<"$err" ||
   ! grep -q "extrapolated" <<<"$err"; then
  echo "FAIL far target: exit $rc, $err"; failures=$((failures + 1))
else
  echo "ok   far target warns: $err"
fi
# Existing outputs are not overwritten without --force.
expect_error "existing output" "fit.json" "--force" -- good.csv --temperature-C 150 -o far
if ! "$HMADEM" fit-burgers good.csv --temperature-C 150 -o far --force >/dev/null 2>&1; then
  echo "FAIL --force did not overwrite"; failures=$((failures + 1))
fi

echo "$failures failed"
[ "$failures" -eq 0 ]
