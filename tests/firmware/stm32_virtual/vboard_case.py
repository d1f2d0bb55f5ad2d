#!/usr/bin/python3
"""ctest: one case of tests/firmware/cases.cmake on the virtual NUCLEO-G474RE.
The capture (make_capture) plays into the ADCs at the image's fs, and the UART
stream and the candump log the image sends decode (`vlp decode`) field for
field equal to `vlp replay` of the same capture: the comparison the QEMU
board passes (tests/firmware/fw_case.py, whose helpers this reuses).

  vboard_case.py --elf ELF (built with VLP_STM32_CONFIG = --config) --svd SVD
                 --readme firmware/README.md --vlp VLP --make-capture BIN
                 --capture "FS FRAMES SEED TONE..." --config "key=value ..."
                 --work DIR --expect same|overrun [--clip-bits N] [--flip P.R.F]
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import types

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import fw_case  # noqa: E402


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s%s" % (" ".join(cmd[:3]), r.returncode, r.stdout[-1500:], r.stderr[-1500:]))
    return r


def main():
    p = argparse.ArgumentParser()
    for a in ("--elf", "--svd", "--readme", "--vlp", "--make-capture", "--capture", "--config", "--work"):
        p.add_argument(a, required=True)
    p.add_argument("--expect", choices=["same", "overrun"], required=True)
    p.add_argument("--clip-bits", type=int)
    p.add_argument("--flip")
    p.add_argument("--dbc", help="firmware/can/vlp.dbc: the CAN log is checked with cantools too (dbc_check.py)")
    p.add_argument("--dbc-python", help="the python with cantools and python-can (the project's .venv)")
    args = p.parse_args()
    for tool in (args.vlp, args.make_capture):
        if not os.access(tool, os.X_OK):
            sys.exit("FAIL: %s: not built (tools/run-tests builds host-release first; or set VLP_HOST_BUILD)" % tool)
    os.makedirs(args.work, exist_ok=True)
    capture = os.path.join(args.work, "capture.wav")
    run([args.make_capture, capture] + args.capture.split())
    words = args.config.split()
    ref = fw_case.reference(types.SimpleNamespace(vlp=args.vlp, work=args.work, tools=""), capture,
                            [w for w in words if not w.startswith(("can=", "config_every="))])

    uart, can, report = (os.path.join(args.work, n) for n in ("uart.bin", "can.log", "report.json"))
    cmd = ["/usr/bin/python3", os.path.join(HERE, "virtual_board.py"), "--elf", args.elf, "--svd", args.svd,
           "--wiring", args.readme, "--capture", capture, "--uart", uart, "--candump", can, "--report", report]
    if args.flip:
        cmd += ["--flip", args.flip]
    r = run(cmd)
    with open(report) as f:
        rep = json.load(f)
    busy = rep.get("busy_cycles_per_sample")
    print("virtual board: %d instructions, %.1f busy cycles per converted sample at 170 MHz (%.0f %% average "
          "load at fs %d), %d UART bytes, %d CAN frames"
          % (rep["instructions"], busy or 0, 100 * (busy or 0) * rep["capture_rate_hz"] / rep["sysclk_hz"],
             rep["capture_rate_hz"], rep["uart_bytes"], rep["can_frames"]))
    print(r.stderr.strip())
    fs = int(dict(w.split("=", 1) for w in words if "=" in w).get("fs", "1000000"))
    if abs(rep["tim6_rate_hz"] - fs) > 1e-6 * fs:
        sys.exit("FAIL: TIM6 updates at %.3f Hz, the case's fs is %d" % (rep["tim6_rate_hz"], fs))
    print("PASS: TIM6 at the case's fs %d; conversions %.3f us < 1/fs" % (fs, 1e6 * max(rep["adc_conversion_s"].values())))

    fw_csv, can_csv = os.path.join(args.work, "firmware.csv"), os.path.join(args.work, "candump.csv")
    run([args.vlp, "decode", uart, "--counters", "--keep-going", "--out", fw_csv])
    run([args.vlp, "decode", "--candump", can, "--counters", "--keep-going", "--out", can_csv])
    fw = fw_case.read_csv(fw_csv)
    can_rows = fw_case.read_csv(can_csv)
    if not fw:
        sys.exit("FAIL: the virtual board sent no window over the UART")
    ref_by_key = {fw_case.key(x): x for x in ref}
    last = fw[-1]
    if args.expect == "overrun":
        flagged = [x for x in fw if int(x["flags"]) & 4]
        untouched = [x for x in fw if int(x["missing_samples"]) == 0 and not int(x["flags"]) & 4]
        bad = [x for x in untouched if not fw_case.same_fields(x, ref_by_key[fw_case.key(x)])]
        if int(last["overruns_total"]) == 0 or not flagged or bad:
            sys.exit("FAIL: overruns_total=%s, %d flagged, %d untouched rows differ" % (last["overruns_total"], len(flagged), len(bad)))
        print("PASS: overruns_total=%s, %d rows flagged overrun, %d untouched rows equal the reference"
              % (last["overruns_total"], len(flagged), len(untouched)))
        return
    # The capture's last partial window never completes: compare what was sent.
    windows = {fw_case.key(x)[0] for x in ref}
    done = max(fw_case.key(x)[0] for x in fw)
    want = [x for x in ref if fw_case.key(x)[0] <= done]
    if done < max(windows) - 1:
        sys.exit("FAIL: the board sent windows up to %d, the reference has %d" % (done, max(windows)))
    for name, rows in (("UART", fw), ("candump", can_rows)):
        got = {fw_case.key(x): x for x in rows}
        diff = [k for k in (fw_case.key(x) for x in want) if k not in got or not fw_case.same_fields(ref_by_key[k], got[k])]
        if diff or len(got) != len(want):
            k = diff[0] if diff else None
            sys.exit("FAIL: %s: %d of %d rows differ (got %d); first %s:\n ref %s\n fw  %s"
                     % (name, len(diff), len(want), len(got), k, ref_by_key.get(k), got.get(k)))
        tail = rows[-1]
        if int(tail["overruns_total"]) or int(tail["dropped_frames"]):
            sys.exit("FAIL: %s: overruns %s, dropped frames %s" % (name, tail["overruns_total"], tail["dropped_frames"]))
        print("PASS: %s: %d rows (%d windows) equal vlp replay field for field" % (name, len(rows), done + 1))
    if args.dbc:
        # Real clients on the G474's own CAN frames: python-can reads the log,
        # cantools decodes every frame strictly against the DBC, each sent
        # window's rows once (the board's clock stamps the log: no capture-time check).
        want_csv = os.path.join(args.work, "sent_reference.csv")
        with open(want_csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(ref[0].keys()), lineterminator="\n")
            w.writeheader()
            w.writerows(want)
        r = run([args.dbc_python or sys.executable, os.path.join(HERE, "..", "dbc_check.py"), args.dbc, can, want_csv])
        print(r.stdout.strip())
    if args.clip_bits:
        window = int(dict(w.split("=", 1) for w in words if "=" in w).get("window", "10000"))
        fw_case.check_clipped(capture, args.clip_bits, window, fw)


if __name__ == "__main__":
    main()
