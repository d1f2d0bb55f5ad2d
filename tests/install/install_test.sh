#!/usr/bin/env bash
# Installs the build to a temporary prefix, moves the prefix elsewhere, hides
# the build tree's staged data and the source tree's data/, and runs
# P/bin/vlp reproduce optical-boundaries against its installed data.
# Usage: install_test.sh CMAKE BUILD_DIR SOURCE_DIR
# VLP_INSTALL_TEST_NO_NAMESPACE=1 takes the way of a machine without mount
# namespaces (tests/install/CMakeLists.txt runs both ways).
set -euo pipefail
cmake=$1 build=$2 source=$3
work=$(mktemp -d)
# Where the fallback below hides the data; a run killed (SIGKILL) while they
# were hidden leaves them there, and the next run puts them back first.
hidden_share=$build/share.hidden-by-install-test hidden_data=$source/data.hidden-by-install-test
restore() {
  if [ -e "$hidden_share" ] && [ ! -e "$build/share" ]; then mv "$hidden_share" "$build/share"; fi
  if [ -e "$hidden_data" ] && [ ! -e "$source/data" ]; then mv "$hidden_data" "$source/data"; fi
}
restore
trap 'restore; rm -rf "$work"' EXIT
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
# The run, with the build's share/ and the source's data/ hidden: first a
# check that they are, then one without the installed data, which must fail
# naming the installed table (else vlp found data elsewhere), then the run.
run='build=$1 source=$2 p=$3 work=$4
[ ! -e "$build/share/vlp" ] && [ ! -e "$source/data/reference" ] || { echo "FAIL: the data are not hidden"; exit 1; }
vlp() { env -u VLP_DATA_DIR "$p/bin/vlp" reproduce optical-boundaries --points 2000 --radius-step-mm 50 "$@"; }
mv "$p/share" "$p/share.away"
if vlp --out-dir "$work/none" >/dev/null 2>"$work/none.err" ||
   ! grep -qF "vlp: error: $p/share/vlp/reference/seed002_headline_numbers.csv: " "$work/none.err"; then
  echo "FAIL: without its installed data vlp did not fail on them:"; cat "$work/none.err"; exit 1
fi
mv "$p/share.away" "$p/share"
vlp --out-dir "$work/out" >/dev/null'
if [ -z "${VLP_INSTALL_TEST_NO_NAMESPACE:-}" ] && unshare --mount true 2>/dev/null; then
  # Empty tmpfs over them in a private mount namespace: the tests beside this
  # one still see them.
  unshare --mount bash -euo pipefail -c 'mount -t tmpfs none "$1/share" && mount -t tmpfs none "$2/data"
'"$run" \
    _ "$build" "$source" "$p" "$work"
else
  # In a chroot whose root is no mount point the namespace cannot be made
  # private (and mounts there could reach the tests beside this one): the
  # data are renamed for the run instead, and put back by restore (the test
  # is RUN_SERIAL, so no test runs while they are away).
  echo "note: no private mount namespace: the data hidden by renaming them"
  mv "$build/share" "$hidden_share"
  mv "$source/data" "$hidden_data"
  bash -euo pipefail -c "$run" _ "$build" "$source" "$p" "$work"
  restore
fi
grep -q "^receiver_noise_variance,1.04e-12," "$work/out/seed002_headline.csv" ||
  { echo "FAIL: seed002_headline.csv lacks the paper's value"; cat "$work/out/seed002_headline.csv"; exit 1; }
echo "install test: passed ($p)"
