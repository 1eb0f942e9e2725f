#!/usr/bin/env bash
# hmadem voids: on a bare specimen and on a (fake) run folder, with its snapshot index; the JSON,
# CSV and SVG outputs; refusal to overwrite; bad input exits 2 naming the key.
# $1 = hmadem binary, $2 = source dir; cwd is a scratch folder.
set -u
HMADEM="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf spec out run && mkdir -p spec

# One 10 mm sphere in the middle of a 100 × 50 mm cylinder, one straddling the top (half counts),
# one wholly outside (ignored).
cat > spec/specimen.csv <<'CSV'
x_mm,y_mm,z_mm,radius_mm,body
0,0,25,10,0
20,0,50,5,1
0,0,80,5,2
CSV
"$HMADEM" voids --specimen spec/specimen.csv --diameter-mm 100 --height-mm 50 -o out \
  || fail "bare specimen run"
for f in voids.json voids.csv voids.svg; do [ -s "out/$f" ] || fail "missing out/$f"; done
python3 - <<'PY' || fail "voids.json content"
import json, math
v = json.load(open("out/voids.json"))
solid = 4/3*math.pi*10**3 + 0.5*4/3*math.pi*5**3      # the middle sphere and half the top one
total = math.pi*50**2*50
expect = 100*(1 - solid/total)
assert abs(v["air_voids_pct"] - expect) < 1e-7, (v["air_voids_pct"], expect)   # exact volumes
assert len(v["vertical_pct"]) == 10 and len(v["lateral_pct"]) == 6
# equal-volume layers and regions: their means are the specimen's air voids
assert abs(sum(v["vertical_pct"])/10 - expect) < 1e-6
assert abs(sum(v["lateral_pct"])/6 - expect) < 1e-6
assert v["vertical_pct"][0] == 100.0                # nothing in the bottom layer
assert v["particles_outside"] == 1 and v["particles_partly_outside"] == 1
assert abs(v["region_radii_mm"][-1] - 50) < 1e-12 and abs(v["region_radii_mm"][3] - 50*math.sqrt(0.5)) < 1e-12
assert v["hi_vertical"] > 0 and v["hi_lateral"] > 0
rows = open("out/voids.csv").read().splitlines()
assert rows[0].startswith("kind,index,lower_mm,upper_mm,air_voids_pct"), rows[0]
assert sum(r.startswith("layer,") for r in rows) == 10 and sum(r.startswith("region,") for r in rows) == 6
assert "<svg" in open("out/voids.svg").read()
PY

# Nothing is overwritten silently.
before=$(cat out/voids.json)
"$HMADEM" voids --specimen spec/specimen.csv --diameter-mm 100 --height-mm 50 -o out 2>err.txt
[ $? -eq 2 ] || fail "existing voids.json must be refused with exit 2"
grep -q -- "--force" err.txt || fail "refusal should mention --force"
[ "$(cat out/voids.json)" = "$before" ] || fail "voids.json changed"
# With the mix ratios, eq. 4-1: V_v = 1 − V_CA(1 + r_fa + r_b).
"$HMADEM" voids --specimen spec/specimen.csv --diameter-mm 100 --height-mm 50 -o out --force \
  --fine-to-coarse 0.35 --binder-to-coarse 0.19 >/dev/null || fail "--force"
python3 - <<'PY' || fail "eq. 4-1"
import json, math
v = json.load(open("out/voids.json"))
ca = (4/3*math.pi*10**3 + 0.5*4/3*math.pi*5**3)/(math.pi*50**2*50)
assert abs(v["air_voids_pct"] - 100*(1 - ca*1.54)) < 1e-7, v["air_voids_pct"]
PY

# Bad input: exit 2 and the key named.
expect_bad() {  # expect_bad KEY ARGS...
  local key="$1"; shift
  "$HMADEM" voids "$@" >/dev/null 2>err.txt
  local rc=$?
  [ $rc -eq 2 ] || fail "expected exit 2 for $key, got $rc"
  grep -q -- "$key" err.txt || fail "message should name $key: $(cat err.txt)"
}
expect_bad --diameter-mm --specimen spec/specimen.csv --diameter-mm 0 --height-mm 50 -o bad
expect_bad --layers --specimen spec/specimen.csv --diameter-mm 100 --height-mm 50 --layers 0 -o bad
expect_bad --height-mm --specimen spec/specimen.csv --diameter-mm 100 -o bad
expect_bad --length-mm --specimen spec/specimen.csv --width-mm 100 --height-mm 50 -o bad
printf 'x_mm,y_mm,z_mm,body\n0,0,1,0\n' > spec/noradius.csv
expect_bad radius_mm --specimen spec/noradius.csv --diameter-mm 100 --height-mm 50 -o bad
expect_bad missing.csv --specimen spec/missing.csv --diameter-mm 100 --height-mm 50 -o bad
[ ! -e bad/voids.json ] || fail "bad input must not write"

# A run folder as the engine writes it: a 60 × 40 mm box from z = 5 mm, 30 mm high; a snapshot
# taken earlier at 40 mm height.
mkdir -p run/snapshots
cat > run/summary.json <<'JSON'
{"protocol": "vibratory", "particles": 2,
 "specimen": {"shape": "box", "length_mm": 60, "width_mm": 40, "bottom_mm": 5, "height_mm": 30,
              "fine_to_coarse": 0.0, "binder_to_coarse": 0.0}}
JSON
printf 'x_mm,y_mm,z_mm,radius_mm,body\n30,20,5,4,0\n0,0,20,5,1\n' > run/specimen.csv
printf 'x_mm,y_mm,z_mm,radius_mm,body\n0,0,25,5,1\n' > run/snapshots/specimen_0001.csv
printf 'index,time_s,cycle,height_mm,vtp,specimen\n0,0,0,50,snapshot_0000.vtp,specimen_0000.csv\n1,0.5,10,40,snapshot_0001.vtp,specimen_0001.csv\n' > run/snapshots/index.csv
"$HMADEM" voids run >/dev/null || fail "run folder"
python3 - <<'PY' || fail "run folder voids.json"
import json, math
v = json.load(open("run/voids.json"))
assert v["specimen"]["shape"] == "box" and v["specimen"]["bottom_mm"] == 5
# a sphere centred on a bottom corner has 1/8 inside; the other is whole
solid = 4/3*math.pi*(4**3/8 + 5**3)
assert abs(v["air_voids_pct"] - 100*(1 - solid/(60*40*30))) < 1e-7, v["air_voids_pct"]
assert abs(v["region_half_length_mm"][-1] - 30) < 1e-12 and abs(v["region_half_width_mm"][-1] - 20) < 1e-12
PY
"$HMADEM" voids run --snapshot 1 >/dev/null || fail "--snapshot 1"
python3 - <<'PY' || fail "snapshot voids.json"
import json, math
v = json.load(open("run/voids_snapshot_1/voids.json"))
assert v["specimen"]["height_mm"] == 40 and v["snapshot"] == 1
assert abs(v["air_voids_pct"] - 100*(1 - 4/3*math.pi*125/(60*40*40))) < 1e-7
PY
expect_bad --snapshot run --snapshot 7
python3 -c "
import json; s = json.load(open('run/summary.json')); del s['specimen']['shape']
json.dump(s, open('run/summary.json', 'w'))"
expect_bad specimen.shape run --force
echo "voids_command: ok"
