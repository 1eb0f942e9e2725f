#!/usr/bin/env bash
# Runs a command-line test in a new, empty scratch folder, so a rerun never finds the outputs of
# the previous run (which the commands refuse to overwrite without --force).
# Usage: fresh_dir.sh DIR COMMAND [ARGS...]
set -eu
dir=$1
shift
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir"
exec "$@"
