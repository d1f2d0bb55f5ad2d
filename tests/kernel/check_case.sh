#!/bin/sh
# One VM case as a ctest case: prints its section of the console log
# (run_vm.sh) and passes only on "VLPCASE NAME PASS".
#   check_case.sh CONSOLE_LOG NAME
name=$2
[ -f "$1" ] || { echo "no console log $1 (the VM did not run)"; exit 1; }
log=$(mktemp) && trap 'rm -f "$log"' EXIT
tr -d '\r' < "$1" > "$log"  # the serial console ends lines with CR LF
grep -q '^VLPDONE' "$log" || { echo "the VM did not finish"; tail -n 30 "$log"; exit 1; }
awk -v n="$name" '$0 == "VLPBEGIN " n { on = 1 } on { print } on && index($0, "VLPCASE " n " ") == 1 { exit }' "$log"
grep "^VLPCASE $name " "$log" || { echo "case $name did not run"; exit 1; }
grep -q "^VLPCASE $name PASS\$" "$log"
