#!/usr/bin/python3
"""ctest: the SVD rule check itself rejects what it must (a hole, a read-only
register written, reserved bits changed, a write-only register read) and the
reset values are ST's, so the virtual board's passing run means something."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import svd  # noqa: E402

dev = svd.Device(sys.argv[1])
bad = []


def rejects(what, *a):
    try:
        dev.check(*a)
    except svd.AccessError as e:
        print("PASS: %s: %s" % (what, e))
        return
    bad.append(what)
    print("FAIL: %s accepted" % what)


rejects("a hole in RCC", 0x40021010, 4, True, 0, 0)
rejects("no peripheral", 0x40009000, 4, False, 0, 0)
rejects("DMA1.ISR written", 0x40020000, 4, True, 1, 0)
rejects("IWDG.KR read", 0x40003000, 4, False, 0, 0)
rejects("GPIOA.OTYPER reserved bit 16 set", 0x48000004, 4, True, 1 << 16, 0)
rejects("TIM6.CR2 bit 0 (reserved)", 0x40001004, 4, True, 1, 0)
for p, r, want in (("RCC", "CFGR", 0x5), ("GPIOA", "MODER", 0xABFFFFFF), ("FLASH", "ACR", 0x00040601),
                   ("FDCAN1", "CCCR", 0x1), ("ADC1", "CR", 0x20000000)):
    got = dev.register(p, r).reset
    ok = got == want
    print("%s: %s.%s reset 0x%08X" % ("PASS" if ok else "FAIL", p, r, got))
    if not ok:
        bad.append(r)
if bad:
    sys.exit("FAIL: %d" % len(bad))
print("PASS: SVD rule check")
