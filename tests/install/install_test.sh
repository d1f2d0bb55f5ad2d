#!/usr/bin/env bash
# Installs the build to a temporary prefix, moves the prefix elsewhere, hides
# the build tree's staged data and the source tree's data/ (a private mount
# namespace, so tests running beside this one still see them), and runs
# P/bin/vlp reproduce optical-boundaries against its installed data.
# Usage: install_test.sh CMAKE BUILD_DIR SOURCE_DIR
set -euo pipefail
cmake=$1 build=$2 source=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cmake" --install "$build" --prefix "$work/prefix" >/dev/null
mv "$work/prefix" "$work/moved"
p=$work/moved
for f in bin/vlp share/vlp/reference/seed002_headline_numbers.csv share/vlp/scripts/ga_calibrate.py \
         share/vlp/scripts/plot_cdf.py share/vlp/scripts/plot_multiple_access.py; do
  [ -e "$p/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
# No path of the build or source tree is compiled into the program's help.
help=$(env -u VLP_DATA_DIR "$p/bin/vlp" reproduce weak-calibration --help)
if grep -qF -e "$build" -e "$source" <<<"$help"; then
  echo "FAIL: vlp reproduce weak-calibration --help names a build/source path:"; grep -F -e "$build" -e "$source" <<<"$help"; exit 1
fi
grep -qF "$p/share/vlp/reference" <<<"$help" || { echo "FAIL: help does not default to the installed data: $help"; exit 1; }
# Nor into the program at all (a Release build; debug info and the
# sanitizers' reports carry source paths by design).
if grep -qx 'CMAKE_BUILD_TYPE:STRING=Release' "$build/CMakeCache.txt" &&
   grep -qaF -e "$build" -e "$source" "$p/bin/vlp"; then
  echo "FAIL: $p/bin/vlp contains a build or source path"; exit 1
fi
# The run: the build's share/ and the source's data/ hidden by empty tmpfs in
# a private mount namespace. In a chroot whose root is no mount point the
# namespace cannot be made private (and mounts there could reach the tests
# beside this one), so the run then goes without hiding, said on stdout.
run='env -u VLP_DATA_DIR "$3/bin/vlp" reproduce optical-boundaries --out-dir "$4/out" --points 2000 --radius-step-mm 50 >/dev/null'
if unshare --mount true 2>/dev/null; then
  unshare --mount bash -euo pipefail -c 'mount -t tmpfs none "$1/share" && mount -t tmpfs none "$2/data" && '"$run" \
    _ "$build" "$source" "$p" "$work"
else
  echo "note: no private mount namespace here (a chroot?): ran without hiding the build's data"
  bash -euo pipefail -c "$run" _ "$build" "$source" "$p" "$work"
fi
grep -q "^receiver_noise_variance,1.04e-12," "$work/out/seed002_headline.csv" ||
  { echo "FAIL: seed002_headline.csv lacks the paper's value"; cat "$work/out/seed002_headline.csv"; exit 1; }
echo "install test: passed ($p)"
