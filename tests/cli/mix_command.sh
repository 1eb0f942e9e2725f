#!/usr/bin/env bash
# `hmadem mix`: the report prints for every example, --json parses, bad inputs exit 2 naming the
# key. $1 = hmadem binary, $2 = source dir; runs in a scratch folder.
set -u
hmadem="$1"
src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }

for mix in superpave-19 sma-19 ca-0.1 ca-0.4 ca-0.7 ca-1.0; do
  out=$("$hmadem" mix "$src/examples/mixes/$mix.toml") || fail "$mix: exit $?"
  for word in "Bailey" "CA " "Cut-off study" "upper_mm" "air voids"; do
    grep -q "$word" <<<"$out" || fail "$mix: report lacks '$word'"
  done
  "$hmadem" mix "$src/examples/mixes/$mix.toml" --json > "$mix.json" || fail "$mix --json"
  python3 -m json.tool "$mix.json" > /dev/null || fail "$mix: --json is not JSON"
done
# The JSON carries the numbers: four cut-offs, CA ratio of the ca-0.7 example.
python3 - <<'PY' || fail "json content"
import json
r = json.load(open("superpave-19.json"))
assert [c["cutoff_mm"] for c in r["cutoff_study"]["cutoffs"]] == [9.5, 4.75, 2.36, 1.18]
assert r["bailey"]["nmps_mm"] == 19.0
assert abs(json.load(open("ca-0.7.json"))["bailey"]["ca_ratio"] - 0.7) < 0.005
PY

# Bad inputs: exit code 2 and the key named in the message.
expect_bad() {  # name, key expected in the message, file text
  printf '%s\n' "$3" > "$1.toml"
  "$hmadem" mix "$1.toml" > /dev/null 2> "$1.err"
  code=$?
  [ "$code" -eq 2 ] || fail "$1: exit $code, expected 2"
  grep -q "$2" "$1.err" || fail "$1: message does not name '$2': $(cat "$1.err")"
}
good_head='gsb = 2.65
gb = 1.03
cutoff_mm = 2.36'
grad='[gradation]
sieves_mm = [25, 19, 9.5, 4.75, 2.36, 0.075]
passing_pct = [100, 95, 68, 42, 26, 4]'
expect_bad binder "binder_content_pct" "binder_content_pct = 20
$good_head
$grad"
expect_bad monotone "gradation.passing_pct\[3\]" "binder_content_pct = 5
$good_head
[gradation]
sieves_mm = [25, 19, 9.5, 4.75, 2.36, 0.075]
passing_pct = [100, 95, 68, 72, 26, 4]"
expect_bad unknown "binder_pct" "binder_pct = 5
$good_head
$grad"
expect_bad mold "specimen.diameter_mm" "binder_content_pct = 5
$good_head
$grad
[specimen]
diameter_mm = 20
mass_g = 100"
expect_bad cutoff "cutoff_mm" "binder_content_pct = 5
gsb = 2.65
gb = 1.03
cutoff_mm = 30
$grad"
expect_bad syntax "syntax.toml:1" "binder_content_pct = = 5"
"$hmadem" mix no-such-file.toml > /dev/null 2>&1
[ $? -eq 2 ] || fail "missing file: expected exit 2"
echo "mix_command: ok"
