#!/bin/sh
# The hmadem program for the Python module's tests under the sanitizers (tests/CMakeLists.txt):
# the sanitized extension module is loaded into Debian's python3 with the shared ASan runtime in
# LD_PRELOAD, and LeakSanitizer off for the interpreter's own allocations. The hmadem processes
# the module starts carry the static runtime, which refuses a second one, and their leaks are
# ours: so the preload goes and the leak check comes back before the program runs.
unset LD_PRELOAD
ASAN_OPTIONS=${ASAN_OPTIONS%:detect_leaks=0}
export ASAN_OPTIONS
exec "$HMADEM_SANITIZED_BINARY" "$@"
