#!/usr/bin/env bash
# Usage: check_deps_test.sh SOURCE_DIR
set -euo pipefail
src=$1
check=$src/tools/check-deps
work=$(mktemp -d /var/tmp/check-deps-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# The traces are made here without strace: run-tests runs this test under
# strace, and a traced process cannot trace another.

# 1. The firmware's link: -lstdc++_nano comes from libstdc++-arm-none-eabi-newlib.
#    The linker's --trace lists every file it read.
echo 'int main() { return 0; }' > "$work/m.cpp"
arm-none-eabi-g++ -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 \
  --specs=nano.specs --specs=nosys.specs "$work/m.cpp" -lstdc++_nano -o "$work/m.elf" -Wl,--trace > "$work/link.trace"
grep -q 'libstdc++_nano\.a' "$work/link.trace" || { cat "$work/link.trace"; fail "the linker's trace lacks the archive"; }
"$check" "$work/link.trace" > "$work/ok.out" 2>&1 || { cat "$work/ok.out"; fail "the full list was refused"; }
without=$("$src/tools/install-deps" --list | grep -vx libstdc++-arm-none-eabi-newlib | paste -sd,)
if "$check" --packages "$without" "$work/link.trace" > "$work/missing.out" 2>&1; then
  fail "check-deps passed without libstdc++-arm-none-eabi-newlib"
fi
grep -q 'libstdc++_nano\.a (opened) is from libstdc++-arm-none-eabi-newlib' "$work/missing.out" ||
  { cat "$work/missing.out"; fail "the failure does not name the archive and its package"; }

# 2. A program from no package (as a pyenv shim would be) is refused.
mkdir -p "$work/bin"
printf '#!/bin/sh\nexit 0\n' > "$work/bin/python3"
chmod +x "$work/bin/python3"
# strace's record of running it:
printf '42 execve("%s", [...], 0x7ffd /* 9 vars */) = 0\n' "$work/bin/python3" > "$work/shim.trace"
if "$check" "$work/shim.trace" > "$work/shim.out" 2>&1; then fail "a program from no package passed"; fi
grep -q "$work/bin/python3 (ran) is from no Debian package" "$work/shim.out" || { cat "$work/shim.out"; fail "shim not named"; }

# 3. The project's venv must hold exactly the pins.
if [ -x "$src/.venv/bin/python" ]; then
  grep -v '^cantools==' "$src/tools/python-requirements.txt" > "$work/requirements.txt"
  if "$check" --venv "$src/.venv" --requirements "$work/requirements.txt" "$work/link.trace" > "$work/venv.out" 2>&1; then
    fail "an unpinned venv package passed"
  fi
  grep -q "cantools==45.1.0 is installed but not pinned" "$work/venv.out" || { cat "$work/venv.out"; fail "venv extra not named"; }
else
  fail "$src/.venv is missing: run tools/install-deps"
fi
# 4. depmod's indexes belong to no package: they are the kernel package's
#    (its postinst writes them beside the modules); modprobe.d is read when
#    present (e.g. systemd's, a package we do not install) and is optional.
kdir=$(ls -d /lib/modules/*/ | head -1)
[ -f "${kdir}modules.dep.bin" ] || fail "no depmod index under /lib/modules: is linux-image-amd64 installed?"
kpkg=$(dpkg -S "${kdir}modules.order" | cut -d: -f1)
for f in "${kdir}modules.dep.bin" "${kdir}modules.alias.bin" /lib/modprobe.d/systemd.conf /etc/modprobe.d/x.conf; do
  printf '42 openat(AT_FDCWD, "%s", O_RDONLY|O_CLOEXEC) = 3\n' "$f"
done > "$work/modprobe.trace"
"$check" "$work/modprobe.trace" > "$work/modprobe.out" 2>&1 || { cat "$work/modprobe.out"; fail "the kernel's indexes were refused"; }
without=$("$src/tools/install-deps" --list | grep -vx linux-image-amd64 | paste -sd,)
if "$check" --packages "$without" "$work/modprobe.trace" > "$work/modprobe-missing.out" 2>&1; then
  fail "check-deps passed a depmod index without the kernel package"
fi
grep -q "modules\.[a-z.]*bin (opened) is from $kpkg, which" "$work/modprobe-missing.out" ||
  { cat "$work/modprobe-missing.out"; fail "the index is not charged to $kpkg"; }
# 5. The caches glib's triggers write (no package owns them) pass.
#    (check-deps skips a file that does not exist: a machine without them
#    has nothing to check here.)
: > "$work/glib.trace"
for f in /usr/share/glib-2.0/schemas/gschemas.compiled /usr/lib/x86_64-linux-gnu/gio/modules/giomodule.cache; do
  if [ -f "$f" ]; then printf '43 openat(AT_FDCWD, "%s", O_RDONLY) = 3\n' "$f" >> "$work/glib.trace"; fi
done
"$check" "$work/glib.trace" > "$work/glib.out" 2>&1 || { cat "$work/glib.out"; fail "glib's trigger caches were refused"; }
echo "check-deps test: passed"
