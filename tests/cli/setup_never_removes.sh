#!/usr/bin/env bash
# scripts/setup never removes a user's package (issue 15: it removed python3-paraview, which
# conflicts with python3-vtk9). With fake apt-get, dpkg-query and sudo first on PATH: a package
# apt would remove stops setup with exit 1 naming it and HMADEM_SKIP_PACKAGES, and no install
# runs; without a conflict the install runs with --no-remove; skipped packages are not asked for.
# $1 = hmadem binary (unused), $2 = source dir; cwd is a scratch folder.
set -u
SOURCE="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
mkdir -p bin
cat > bin/dpkg-query <<'SH'
#!/usr/bin/env bash
# Everything is installed but python3-vtk9.
for last; do :; done
[ "$last" = "python3-vtk9" ] && exit 1
printf 'install ok installed'
SH
cat > bin/apt-get <<'SH'
#!/usr/bin/env bash
echo "apt-get $*" >> "$APT_LOG"
case " $* " in
  *" -s "*) [ -n "${FAKE_REMOVES:-}" ] && echo "Remv $FAKE_REMOVES [5.11.0-2]"; echo "Inst python3-vtk9" ;;
esac
exit 0
SH
printf '#!/usr/bin/env bash\n"$@"\n' > bin/sudo
chmod +x bin/*
export PATH="$PWD/bin:$PATH" APT_LOG="$PWD/apt.log"

# A conflict: setup stops, says what and what to do, installs nothing.
: > apt.log
FAKE_REMOVES=python3-paraview bash "$SOURCE/scripts/setup" > out.txt 2> err.txt
code=$?
[ "$code" -eq 1 ] || fail "a conflict exits 1 (got $code)"
grep -q "python3-paraview" err.txt || fail "message names the package apt would remove: $(cat err.txt)"
grep -q "HMADEM_SKIP_PACKAGES" err.txt || fail "message says how to keep it"
grep -q "Nothing was installed or removed" err.txt || fail "message says nothing changed"
if grep -v -- " -s " apt.log | grep -q "install"; then fail "an install ran: $(cat apt.log)"; fi

# No conflict: the install runs, with --no-remove.
: > apt.log
bash "$SOURCE/scripts/setup" > out.txt 2> err.txt || fail "setup without conflict: $(cat err.txt)"
grep -v -- " -s " apt.log | grep "install" | grep -q -- "--no-remove" \
  || fail "install runs with --no-remove: $(cat apt.log)"

# A skipped package is not asked for: nothing is missing, apt is not called.
: > apt.log
HMADEM_SKIP_PACKAGES="python3-vtk9" bash "$SOURCE/scripts/setup" > out.txt 2> err.txt \
  || fail "setup with a skipped package"
[ ! -s apt.log ] || fail "apt-get called though nothing is missing: $(cat apt.log)"
grep -q "present" out.txt || fail "says all present: $(cat out.txt)"
echo "setup_never_removes: ok"
