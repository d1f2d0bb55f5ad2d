#!/bin/bash
# Boots Debian's kernel under qemu-system-x86_64 (TCG) with a busybox
# initramfs built from this machine's own packages, runs guest_cases.sh in
# it and leaves the serial console in OUT/console.log (check_case.sh reads
# each case from it). Cached under CACHE/<kernel version>: the out-of-tree
# gpio-sim.ko (Debian's kernel has neither GPIO_SIM nor IRQ_SIM) and the base
# initramfs (busybox, modules, iproute2, can-utils, gpiod, their libraries);
# the payload (vlp, the test programs, the data) is packed on every run.
#
#   run_vm.sh CACHE OUT VLP LIVE_TESTS LIVE_BOARD_TESTS GPIO_SIM_PROBE MAKE_KERNEL_DATA VENV
# VENV: the project's .venv (python-can and cantools for the DBC case, with
# Debian's python3.11 and its standard library).
# Anything missing is an error, never a skip: tools/install-deps installs it.
set -euo pipefail
fail() { echo "kernel-vm: error: $*" >&2; exit 1; }
here=$(cd "$(dirname "$0")" && pwd)
cache_root=$1 out=$2 vlp=$3 live_tests=$4 board_tests=$5 probe=$6 make_data=$7 venv=$8
python=/usr/bin/python3.11
site=$venv/lib/python3.11/site-packages
py_packages="can cantools bitstruct textparser wrapt packaging crccheck typing_extensions.py argparse_addons.py"
for p in $py_packages; do [ -e "$site/$p" ] || fail "$site/$p missing (tools/install-deps makes the .venv)"; done
[ -x $python ] || fail "$python missing"

for tool in qemu-system-x86_64 cpio gzip make modprobe canplayer candump cansend gpioset gpiomon gpioget \
            /usr/sbin/ip /bin/busybox ldd xz; do
  command -v "$tool" >/dev/null || fail "$tool not found (tools/install-deps installs the kernel-VM packages)"
done
ldd /bin/busybox >/dev/null 2>&1 && fail "/bin/busybox is dynamic (install busybox-static)"

# The newest installed kernel with its headers (linux-image-amd64, linux-headers-amd64).
kver=
for image in $(ls -v /boot/vmlinuz-* 2>/dev/null); do
  v=${image#/boot/vmlinuz-}
  [ -f "/lib/modules/$v/build/Makefile" ] && [ -d "/lib/modules/$v/kernel/net/can" ] && kver=$v
done
[ -n "$kver" ] || fail "no /boot/vmlinuz-* with /lib/modules/*/build (install linux-image-amd64 linux-headers-amd64)"
[ -r "/boot/vmlinuz-$kver" ] || fail "/boot/vmlinuz-$kver is not readable"
source_tar=$(ls /usr/src/linux-source-*.tar.xz 2>/dev/null | head -n1)
cache=$cache_root/$kver
mkdir -p "$cache" "$out"
echo "kernel-vm: kernel $kver, cache $cache"

# gpio-sim.ko: drivers/gpio/gpio-sim.c with kernel/irq/irq_sim.c in one module.
# irq_to_desc() is not exported to modules; generic_handle_irq() does the same.
if [ ! -f "$cache/gpio-sim/gpio-sim.ko" ]; then
  [ -n "$source_tar" ] || fail "no /usr/src/linux-source-*.tar.xz (install linux-source-6.1)"
  rm -rf "$cache/gpio-sim" "$cache/src" && mkdir -p "$cache/gpio-sim" "$cache/src"
  top=$(basename "$source_tar" .tar.xz)  # the tarball's top directory, e.g. linux-source-6.1
  tar -xJf "$source_tar" -C "$cache/src" "$top/drivers/gpio/gpio-sim.c" "$top/drivers/gpio/gpiolib.h" \
      "$top/kernel/irq/irq_sim.c"
  cp "$cache/src/$top/drivers/gpio/gpio-sim.c" "$cache/gpio-sim/gpio-sim-core.c"
  cp "$cache/src/$top/drivers/gpio/gpiolib.h" "$cache/src/$top/kernel/irq/irq_sim.c" "$cache/gpio-sim/"
  sed -i 's/handle_simple_irq(irq_to_desc(irqnum));/generic_handle_irq(irqnum);/' "$cache/gpio-sim/irq_sim.c"
  grep -q 'generic_handle_irq(irqnum);' "$cache/gpio-sim/irq_sim.c" || fail "irq_sim.c: the expected line is not there"
  printf 'obj-m := gpio-sim.o\ngpio-sim-y := gpio-sim-core.o irq_sim.o\n' > "$cache/gpio-sim/Kbuild"
  make -s -C "/lib/modules/$kver/build" M="$cache/gpio-sim" modules > "$cache/gpio-sim/build.log" 2>&1 ||
    { cat "$cache/gpio-sim/build.log" >&2; fail "gpio-sim.ko did not build"; }
  rm -rf "$cache/src"
fi

# Copies programs and the shared libraries ldd names into root $1.
add_programs() {
  local root=$1; shift
  for p in "$@"; do
    mkdir -p "$root$(dirname "$p")" && cp -L "$p" "$root$p"
    for lib in $(ldd "$p" | awk '/=> \// { print $3 } /^\t\/lib/ { print $1 }'); do
      [ -e "$root$lib" ] || { mkdir -p "$root$(dirname "$lib")" && cp -L "$lib" "$root$lib"; }
    done
  done
}

pack() { (cd "$1" && find . | cpio -o -H newc --quiet | gzip -1) > "$2"; }

base_key=$( (cat "$0" "$here/guest_init.sh"; ls "$site") | sha256sum | cut -c1-16)
if [ ! -f "$cache/base-$base_key.cpio.gz" ]; then
  root=$cache/base-root && rm -rf "$root" && mkdir -p "$root/bin" "$root/kt/mod"
  cp /bin/busybox "$root/bin/busybox" && ln -s busybox "$root/bin/sh"
  add_programs "$root" /usr/sbin/ip "$(command -v canplayer)" "$(command -v candump)" "$(command -v cansend)" \
      "$(command -v gpioset)" "$(command -v gpiomon)" "$(command -v gpioget)" "$(command -v gpioinfo)"
  # Python for the python-can/cantools case: the interpreter, its standard library, the venv's packages.
  add_programs "$root" $python
  ln -s python3.11 "$root/usr/bin/python3"
  mkdir -p "$root/usr/lib/python3.11" "$root/kt/py"
  (cd /usr/lib/python3.11 && tar -c --exclude=./idlelib --exclude=./tkinter --exclude=./turtledemo \
     --exclude=./ensurepip --exclude=./lib2to3 --exclude=./test --exclude='./config-*' \
     --exclude=./site-packages --exclude=./dist-packages .) | tar -x -C "$root/usr/lib/python3.11"
  for so in "$root"/usr/lib/python3.11/lib-dynload/*.so; do
    for lib in $(ldd "$so" | awk '/=> \// { print $3 }'); do
      [ -e "$root$lib" ] || { mkdir -p "$root$(dirname "$lib")" && cp -L "$lib" "$root$lib"; }
    done
  done
  for p in $py_packages; do cp -rL "$site/$p" "$root/kt/py/"; done
  cp -r "$site"/*.dist-info "$root/kt/py/"  # importlib.metadata: the packages' versions
  : > "$root/kt/modules.order"
  for m in can-raw vcan configfs; do
    modprobe -S "$kver" --show-depends "$m" | awk '$1 == "insmod" { print $2 }'
  done | awk '!seen[$0]++' | while read -r ko; do
    cp "$ko" "$root/kt/mod/" && echo "/kt/mod/$(basename "$ko")" >> "$root/kt/modules.order"
  done
  cp "$cache/gpio-sim/gpio-sim.ko" "$root/kt/mod/" && echo /kt/mod/gpio-sim.ko >> "$root/kt/modules.order"
  install -m 755 "$here/guest_init.sh" "$root/init"
  rm -f "$cache"/base-*.cpio.gz
  pack "$root" "$cache/base-$base_key.cpio.gz"
  rm -rf "$root"
fi

# The payload: what is being tested, fresh every run.
payload=$out/payload-root && rm -rf "$payload" && mkdir -p "$payload/kt/bin" "$payload/kt/data"
add_programs "$payload" "$vlp" "$live_tests" "$board_tests" "$probe"
for p in "$vlp" "$live_tests" "$board_tests" "$probe"; do ln -s "$p" "$payload/kt/bin/$(basename "$p")"; done
"$make_data" "$payload/kt/data"
install -m 755 "$here/guest_cases.sh" "$payload/kt/guest_cases.sh"
install -m 644 "$here/guest_python_can.py" "$payload/kt/guest_python_can.py"
install -m 644 "$here/../../firmware/can/vlp.dbc" "$payload/kt/data/vlp.dbc"
pack "$payload" "$out/payload.cpio.gz"
rm -rf "$payload"
cat "$cache/base-$base_key.cpio.gz" "$out/payload.cpio.gz" > "$out/initrd.img"

rm -f "$out/console.log"
start=$(date +%s)
# TCG (KVM hangs here); 2 vCPUs so a prober and vlp run side by side.
timeout 900 qemu-system-x86_64 -machine q35 -accel tcg -smp 2 -m 1024 -nodefaults -no-reboot \
  -display none -monitor none -serial "file:$out/console.log" \
  -kernel "/boot/vmlinuz-$kver" -initrd "$out/initrd.img" \
  -append "console=ttyS0 quiet loglevel=3 panic=-1 rdinit=/init" || fail "qemu failed or timed out (status $?)"
echo "kernel-vm: the VM ran $(( $(date +%s) - start )) s"
grep -q '^VLPDONE' "$out/console.log" || { tail -n 40 "$out/console.log" >&2; fail "the VM did not finish its cases"; }
grep '^VLPCASE' "$out/console.log"
