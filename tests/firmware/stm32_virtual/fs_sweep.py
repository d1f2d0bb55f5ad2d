#!/usr/bin/python3
"""ctest: the highest fs at which 8 emitters x 4 channels run on the virtual
board without overrun (instructions at 170 MHz; the chip's wait states only
lower it). Each image has one fs compiled in; each runs a capture at its fs
and its windows are decoded. Passes when the rows of every overrun-free fs
equal `vlp replay` field for field and some fs is overrun-free; prints the
table and the highest such fs.

  fs_sweep.py --svd SVD --readme README --vlp VLP --make-capture BIN --work DIR
              --config "method=iq ... (no fs)" --frames N FS=ELF ...
"""
import argparse
import json
import os
import subprocess
import sys
import types

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import fw_case  # noqa: E402

TONES = "50000:0.1:0.1 60000:-0.2:0.3 70000:0.3:-0.4 80000:-0.4:-0.1 90000:0.5:0.2 100000:-0.6:0.0 110000:0.7:-0.7 120000:0.0:0.8"


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s" % (" ".join(cmd[:3]), r.returncode, r.stderr[-1500:]))
    return r


def main():
    p = argparse.ArgumentParser()
    for a in ("--svd", "--readme", "--vlp", "--make-capture", "--work", "--config"):
        p.add_argument(a, required=True)
    p.add_argument("--frames", type=int, default=16384)
    p.add_argument("images", nargs="+", help="FS=ELF")
    args = p.parse_args()
    for tool in (args.vlp, args.make_capture):
        if not os.access(tool, os.X_OK):
            sys.exit("FAIL: %s: not built (tools/run-tests builds host-release first; or set VLP_HOST_BUILD)" % tool)
    results = []
    for item in args.images:
        fs, elf = item.split("=", 1)
        work = os.path.join(args.work, "fs_%s" % fs)
        os.makedirs(work, exist_ok=True)
        capture = os.path.join(work, "capture.wav")
        run([args.make_capture, capture, fs, str(args.frames), "12"] + TONES.split())
        words = args.config.split() + ["fs=" + fs]
        ref = fw_case.reference(types.SimpleNamespace(vlp=args.vlp, work=work, tools=""), capture, words)
        uart, report = os.path.join(work, "uart.bin"), os.path.join(work, "report.json")
        run(["/usr/bin/python3", os.path.join(HERE, "virtual_board.py"), "--elf", elf, "--svd", args.svd,
             "--wiring", args.readme, "--capture", capture, "--uart", uart,
             "--candump", os.path.join(work, "can.log"), "--report", report])
        csv_path = os.path.join(work, "firmware.csv")
        run([args.vlp, "decode", uart, "--counters", "--keep-going", "--out", csv_path])
        fw = fw_case.read_csv(csv_path)
        with open(report) as f:
            rep = json.load(f)
        overruns = int(fw[-1]["overruns_total"]) if fw else -1
        ref_by_key = {fw_case.key(x): x for x in ref}
        same = bool(fw) and all(fw_case.same_fields(x, ref_by_key[fw_case.key(x)]) for x in fw)
        results.append((int(fs), overruns, same, len(fw), rep["busy_fraction"], rep.get("busy_cycles_per_sample"),
                        rep["longest_awake_cycles"]))
    print("fs (S/s)   overruns  rows  equal-to-replay  busy   busy cycles/sample  longest burst (cycles)  block period (cycles)")
    for fs, ov, same, n, busy, per, burst in sorted(results):
        print("%9d  %8d  %4d  %15s  %4.0f%%  %18s  %22d  %21d" % (fs, ov, n, same, 100 * busy,
              "%.1f" % per if per else "-", burst, 512 * 170000000 // fs))
    clean = [r for r in results if r[1] == 0]
    if not clean:
        sys.exit("FAIL: every fs overruns")
    bad = [r for r in clean if not r[2]]
    if bad:
        sys.exit("FAIL: fs %d runs without overrun but its rows differ from vlp replay" % bad[0][0])
    best = max(r[0] for r in clean)
    worse = [r[0] for r in results if r[1] != 0]
    print("PASS: 8 emitters x 4 channels run without overrun up to fs = %d S/s%s" % (
        best, (" (overrun from %d S/s)" % min(worse)) if worse else ""))


if __name__ == "__main__":
    main()
