#!/bin/sh
# /init of the VM test's initramfs (tests/kernel): mounts, loads the CAN and
# gpio-sim modules, brings up vcan0 (FD MTU) and runs the cases; every line
# goes to the serial console, which the host reads back (run_vm.sh).
export PATH=/bin:/sbin:/usr/bin:/usr/sbin
/bin/busybox --install -s /bin
mkdir -p /proc /sys /dev /tmp /run
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
mkdir -p /dev/pts && mount -t devpts devpts /dev/pts
# No tmpfs on /tmp: the initramfs root is already in RAM, and the payload
# keeps each binary at its host path (the tests name the vlp they run by it),
# which is under /tmp when the clone is.
echo "VLPVM kernel $(uname -r)"
for m in $(cat /kt/modules.order); do
  insmod "$m" || echo "VLPVM insmod $m failed"
done
mount -t configfs none /sys/kernel/config
# Paced canplayer replays under TCG lose nothing only with a large socket queue.
echo 4194304 > /proc/sys/net/core/rmem_default
/usr/sbin/ip link set lo up
cd /kt && /bin/sh /kt/guest_cases.sh
echo "VLPDONE"
sync
poweroff -f
