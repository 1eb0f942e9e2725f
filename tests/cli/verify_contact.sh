#!/usr/bin/env bash
# hmadem verify-contact: files and keys of the contract (issue 3), the accuracy of the document's
# relaxation case (fig. 2.8, within 0.5 % of eq. 2.41), a sinusoid's |E*| and phase (1 %, 0.5°),
# and exit code 2 for bad parameters. $1 = hmadem binary, $2 = source dir; cwd is scratch.
set -euo pipefail
hmadem=$1
fail() { echo "FAIL: $*" >&2; exit 1; }
doc=(--Km 1.2e8 --Cm 3e8 --Kk 1.2e8 --Ck 3e8)
rm -rf relax sine creep film bad1 bad2 bad3 bad4 bad5 bad6 err.txt  # the scratch folder outlives a run

"$hmadem" verify-contact --test relaxation "${doc[@]}" -o relax >/dev/null
[ -f relax/verify.csv ] || fail "no verify.csv"
[ "$(head -1 relax/verify.csv)" = "time_s,simulated,analytic" ] || fail "verify.csv header"
[ "$(wc -l < relax/verify.csv)" -gt 100 ] || fail "verify.csv too short"
python3 - relax/summary.json <<'EOF' || fail "relaxation summary"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["test"] == "relaxation", s
assert s["max_relative_error"] < 0.005, s["max_relative_error"]
EOF

# Superpave 150 °C (table 3.1) in contact form for two 2.36 mm aggregates: K = E·D, C = η·D.
sp=(--Km 47105.6 --Cm 2432820.16 --Kk 45441.8 --Ck 8772.12)
"$hmadem" verify-contact --test sinusoid "${sp[@]}" --amplitude 0.01 --frequency 10 \
  --radius 1.18e-3 -o sine >/dev/null
python3 - sine/summary.json <<'EOF' || fail "sinusoid summary"
import json, sys
s = json.load(open(sys.argv[1]))
for k in ("max_relative_error", "stiffness_modulus_simulated", "stiffness_modulus_analytic",
          "phase_deg_simulated", "phase_deg_analytic"):
    assert k in s, k
assert s["preload_N"] == 0.02, s["preload_N"]  # default: twice the amplitude
assert abs(s["stiffness_modulus_simulated"] / s["stiffness_modulus_analytic"] - 1) < 0.01, s
assert abs(s["phase_deg_simulated"] - s["phase_deg_analytic"]) < 0.5, s
EOF

"$hmadem" verify-contact --test creep "${doc[@]}" --force 1000 --duration 5 -o creep >/dev/null
python3 -c "import json; s=json.load(open('creep/summary.json')); assert s['max_relative_error'] < 0.005, s" \
  || fail "creep summary"

# With a film (issue 13): the creep saturates at the squeezable film 2t = 4 mm, against the closed
# form filmCreepCompression (1e-3), and the summary says so.
"$hmadem" verify-contact --test creep "${doc[@]}" --film-thickness-um 2000 -o film >/dev/null
python3 - film/summary.json film/verify.csv <<'EOF' || fail "film creep summary"
import csv, json, sys
s = json.load(open(sys.argv[1]))
assert s["simulated"] == "film_compression_m" and s["analytic_kind"] == "closed_form", s
assert abs(s["squeezable_film_m"] - 4e-3) < 1e-12, s
assert s["max_relative_error"] < 1e-3, s["max_relative_error"]
rows = list(csv.DictReader(open(sys.argv[2])))
assert 0.99 * 4e-3 < float(rows[-1]["simulated"]) < 4e-3, rows[-1]
EOF

expect2() {
  set +e
  "$hmadem" verify-contact "$@" >/dev/null 2>err.txt
  local rc=$?
  set -e
  [ $rc -eq 2 ] || fail "exit $rc (expected 2) for: $*"
  [ -s err.txt ] || fail "no message for: $*"
}
expect2 --test relaxation --Km -1 --Cm 3e8 --Kk 1.2e8 --Ck 3e8 -o bad1
expect2 --test relaxation --Km 1.2e8 --Cm 0 --Kk 1.2e8 --Ck 3e8 -o bad2
expect2 --test creep "${doc[@]}" --mass 1 --dt 1e-3 -o bad3  # limit 2·sqrt(1/1.2e8) ≈ 1.8e-4 s
grep -q "stability limit" err.txt || fail "the --dt message names the stability limit"
expect2 --test sinusoid "${doc[@]}" --frequency 1 -o bad4  # no amplitude
expect2 --test wobble "${doc[@]}" -o bad5
expect2 --test sinusoid "${doc[@]}" --amplitude 1 --frequency 1 --film-thickness-um 500 -o bad6
grep -q "film-thickness-um" err.txt || fail "the film's sinusoid refusal names the flag"
expect2 --test relaxation "${doc[@]}" -o relax  # output exists, no --overwrite
"$hmadem" verify-contact --test relaxation "${doc[@]}" --duration 1 -o relax --overwrite >/dev/null
echo "verify-contact: ok"
