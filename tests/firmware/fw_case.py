#!/usr/bin/python3
"""One firmware test case: make a capture, replay it on the host (reference),
run the firmware (host board or QEMU) on it, decode its UART bytes and compare
field for field.

  fw_case.py --tools DIR --work DIR --capture "FS FRAMES SEED TONE..."
             --config "key=value ..." (--host BIN | --qemu ELF)
             [--vlp BIN] --expect same|overrun|dropped
             [--candump [--dbc vlp.dbc --dbc-python .venv/bin/python]]

--tools holds make_capture, reference_replay and vlp-decode (host programs).
If --vlp names a `vlp` with the replay subcommand, its output is the
reference; otherwise reference_replay (the same Receiver::Process call).
"""
import argparse
import csv
import os
import subprocess
import sys

COLUMNS = ["window", "t_s", "emitter", "frequency_hz", "x_mm", "y_mm", "amplitude", "snr_db", "flags"]
QEMU_TIMEOUT_S = 120


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("FAIL: %s exited %d\nstdout: %s\nstderr: %s" % (" ".join(cmd), r.returncode, r.stdout[-2000:], r.stderr[-2000:]))
    return r


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for c in COLUMNS:
        if rows and c not in rows[0]:
            sys.exit("FAIL: %s lacks column %s" % (path, c))
    return rows


def key(row):
    return (int(row["window"]), int(row["emitter"]))


def same_fields(a, b):
    # Text of every replay column: both sides print host/replay's formats.
    return all(a[c] == b[c] for c in COLUMNS)


def reference(args, capture, config_words):
    out = os.path.join(args.work, "reference.csv")
    if args.vlp and subprocess.run([args.vlp, "replay", "--help"], capture_output=True).returncode == 0:
        # The firmware's own words, converted by the one schema (vlp config).
        toml = os.path.join(args.work, "receiver.toml")
        run([args.vlp, "config", "--from-words"] + config_words + ["--out", toml])
        r = run([args.vlp, "replay", capture, "--config", toml])
        print("reference: vlp replay")
    else:
        r = run([os.path.join(args.tools, "reference_replay"), capture] + config_words)
        print("reference: reference_replay (Receiver::Process; vlp replay not built)")
    with open(out, "w") as f:
        f.write(r.stdout)
    return read_csv(out)


def check_clipped(capture, bits, n, fw):
    """The firmware's clipped count of each window against a direct count."""
    import array
    import struct
    with open(capture, "rb") as f:
        data = f.read()
    at = data.index(b"data") + 8
    samples = array.array("h", data[at:at + struct.unpack_from("<I", data, at - 4)[0]])
    low, high = -(1 << (bits - 1)), (1 << (bits - 1)) - 1
    by_window = {int(r["window"]): int(r["clipped_samples"]) for r in fw}
    total = 0
    for w, got in sorted(by_window.items()):
        chunk = samples[4 * w * n:4 * (w + 1) * n]
        want = sum(1 for v in chunk if v <= low or v >= high)
        if got != want:
            sys.exit("FAIL: window %d: firmware counted %d clipped channel-samples, the capture has %d" % (w, got, want))
        total += want
    if total == 0:
        sys.exit("FAIL: no clipped samples: the case does not test the count")
    print("PASS: clipped_samples of %d windows equal a direct count (%d in all)" % (len(by_window), total))


def check_flagged(specs, fw):
    """Each named emitter's every row carries its fault flag; the others carry no fault flag."""
    masks = {int(e): int(m) for e, m in (s.split(":") for s in specs)}
    counts = {e: 0 for e in masks}
    for r in fw:
        e, flags = int(r["emitter"]), int(r["flags"])
        if e in masks:
            if not flags & masks[e]:
                sys.exit("FAIL: window %s emitter %d flags %d lack %d" % (r["window"], e, flags, masks[e]))
            counts[e] += 1
        elif flags & (16 | 32):
            sys.exit("FAIL: window %s emitter %d (present, on the PSD) has flags %d" % (r["window"], e, flags))
    if any(n == 0 for n in counts.values()):
        sys.exit("FAIL: no rows of emitters %s" % [e for e, n in counts.items() if n == 0])
    print("PASS: every row of emitters %s flagged %s, no fault flag on the others"
          % (sorted(masks), [masks[e] for e in sorted(masks)]))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--tools", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--capture", required=True)
    p.add_argument("--config", required=True)
    p.add_argument("--host")
    p.add_argument("--qemu")
    p.add_argument("--vlp")
    p.add_argument("--expect", choices=["same", "overrun", "dropped"], required=True)
    p.add_argument("--clip-bits", type=int, help="check every window's clipped_samples against a count of the "
                   "capture's channel-samples at or beyond the rails of this ADC width (and that some are)")
    p.add_argument("--low-signal-mixed", action="store_true", help="check that some rows, not all, carry the "
                   "low_signal flag (2): the thresholds of the config words are applied and can fail the case")
    p.add_argument("--flagged", action="append", default=[], metavar="EMITTER:MASK",
                   help="every row of EMITTER carries a flag of MASK (16 off_psd, 32 not_detected), and no row of "
                   "an emitter not named carries 16 or 32 (repeatable)")
    p.add_argument("--candump", action="store_true")
    p.add_argument("--dbc", help="firmware/can/vlp.dbc: decode the candump log with it too (cantools, strict)")
    p.add_argument("--dbc-python", help="the python with cantools and python-can (the project's .venv)")
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    capture = os.path.join(args.work, "capture.wav")
    run([os.path.join(args.tools, "make_capture"), capture] + args.capture.split())
    uart = os.path.join(args.work, "uart.bin")
    config_words = args.config.split()
    ref = reference(args, capture, [w for w in config_words if not w.startswith(("dma_rate_percent=", "link_bytes_per_block=", "can=", "config_every="))])

    words = ["capture=" + capture] + config_words
    if args.host:
        r = run([args.host] + words + ["out=" + uart])
    else:
        cmd = ["timeout", str(QEMU_TIMEOUT_S), "qemu-system-arm", "-M", "mps2-an386", "-display", "none",
               "-monitor", "none", "-serial", "file:" + uart,
               "-semihosting-config", "enable=on,target=native",
               "-icount", "shift=0,align=off,sleep=off", "-kernel", args.qemu, "-append", " ".join(words)]
        r = run(cmd)
    print(r.stderr.strip())

    decoded = os.path.join(args.work, "firmware.csv")
    decode = [os.path.join(args.tools, "vlp-decode"), "decode", uart, "--counters", "--out", decoded]
    if args.expect == "dropped":
        decode.append("--keep-going")
    d = run(decode)
    fw = read_csv(decoded)
    can_rows = None
    if args.candump:
        can_csv = os.path.join(args.work, "candump.csv")
        c = run([os.path.join(args.tools, "vlp-decode"), "decode", "--candump", uart + ".candump", "--counters",
                 "--out", can_csv])
        # The CAN link has room for every frame: a gap or duplicate reported is a decoder bug
        # (issue 13 bug 1: classic configs counted as sequence 0).
        if c.stderr.strip():
            sys.exit("FAIL: the candump decode warns on a complete log:\n" + c.stderr[-2000:])
        can_rows = read_csv(can_csv)

    if not ref:
        sys.exit("FAIL: reference produced no rows")
    ref_by_key = {key(r): r for r in ref}
    fw_by_key = {key(r): r for r in fw}
    if len(fw_by_key) != len(fw):
        sys.exit("FAIL: duplicate (window, emitter) rows from the firmware")
    last = fw[-1] if fw else None
    if args.expect == "same":
        if len(fw) != len(ref):
            sys.exit("FAIL: firmware gave %d rows, reference %d" % (len(fw), len(ref)))
        bad = [k for k in ref_by_key if k not in fw_by_key or not same_fields(ref_by_key[k], fw_by_key[k])]
        if bad:
            k = bad[0]
            sys.exit("FAIL: %d rows differ; first %s:\n ref %s\n fw  %s" % (len(bad), k, ref_by_key[k], fw_by_key.get(k)))
        if int(last["overruns_total"]) != 0 or int(last["dropped_frames"]) != 0:
            sys.exit("FAIL: unexpected overruns/drops: %s" % last)
        if args.low_signal_mixed:
            low = sum(1 for r in fw if int(r["flags"]) & 2)
            if low == 0 or low == len(fw):
                sys.exit("FAIL: %d of %d rows flagged low_signal: the thresholds decide nothing" % (low, len(fw)))
            print("PASS: %d of %d rows flagged low_signal, as the reference" % (low, len(fw)))
        if args.flagged:
            check_flagged(args.flagged, fw)
        if args.clip_bits:
            window = int(dict(w.split("=", 1) for w in config_words if "=" in w).get("window", "10000"))
            check_clipped(capture, args.clip_bits, window, fw)
        print("PASS: %d rows (%d windows) equal field for field" % (len(fw), len({k[0] for k in fw_by_key})))
        same_bytes(args, uart, os.path.join(args.work, "reference.csv"))
        check_can(args, can_rows, ref, os.path.join(args.work, "reference.csv"), uart, config_words)
        return
    # Overrun / dropped: rows untouched by the fault still equal the reference.
    untouched = [r for r in fw if int(r["missing_samples"]) == 0 and not int(r["flags"]) & 4]
    mismatched = [r for r in untouched if not same_fields(r, ref_by_key[key(r)])]
    if mismatched:
        sys.exit("FAIL: %d untouched rows differ from the reference; first %s" % (len(mismatched), mismatched[0]))
    if args.expect == "overrun":
        flagged = [r for r in fw if int(r["flags"]) & 4]
        if int(last["overruns_total"]) == 0 or not flagged:
            sys.exit("FAIL: no overrun counted/flagged: %s" % last)
        if any(int(r["missing_samples"]) > 0 and not int(r["flags"]) & 4 for r in fw):
            sys.exit("FAIL: a window with missing samples is not flagged")
        if key(fw[-1])[0] != key(ref[-1])[0] and key(fw[-1])[0] < key(ref[-1])[0] - 1:
            sys.exit("FAIL: processing stopped at window %d of %d" % (key(fw[-1])[0], key(ref[-1])[0]))
        print("PASS: overruns_total=%s, %d rows flagged overrun, %d untouched rows equal the reference, last window %d"
              % (last["overruns_total"], len(flagged), len(untouched), key(fw[-1])[0]))
    else:
        if int(last["dropped_frames"]) == 0 or len(fw) >= len(ref):
            sys.exit("FAIL: no dropped frames counted: %s" % last)
        if "frames missing" not in d.stderr:
            sys.exit("FAIL: decode did not report the sequence gaps: %s" % d.stderr)
        print("PASS: dropped_frames=%s counted, %d of %d rows arrived, all equal the reference"
              % (last["dropped_frames"], len(fw), len(ref)))
    if args.expect == "overrun":
        check_can(args, can_rows, fw, decoded, uart, config_words)  # CAN carries what the UART carried
    else:
        check_can(args, can_rows, ref, os.path.join(args.work, "reference.csv"), uart, config_words)


def same_bytes(args, uart, reference_csv):
    """`vlp decode` of the firmware's frames prints replay's bytes: the same columns, the same text
    (one impact-row codec, docs/impact-rows.md), for the UART stream and the candump log."""
    with open(reference_csv, "rb") as f:
        want = f.read()
    streams = [[uart]] + ([["--candump", uart + ".candump"]] if args.candump else [])
    for stream in streams:
        got = subprocess.run([os.path.join(args.tools, "vlp-decode"), "decode"] + stream, capture_output=True)
        if got.returncode != 0 or got.stdout != want:
            sys.exit("FAIL: `vlp decode %s` does not print the reference's bytes (exit %d; %d vs %d bytes)"
                     % (" ".join(stream), got.returncode, len(got.stdout), len(want)))
    print("PASS: vlp decode of %s prints the reference's %d bytes" % (" and ".join(s[-1] for s in streams), len(want)))


def check_can(args, can_rows, want, want_csv, uart, config_words):
    """The candump log decodes (vlp decode --candump, and cantools with the DBC) to `want`."""
    if can_rows is None:
        return
    if len(can_rows) != len(want) or any(not same_fields(a, b) for a, b in zip(can_rows, want)):
        sys.exit("FAIL: the candump decode differs from %s" % os.path.basename(want_csv))
    print("PASS: candump decode: %d rows equal %s field for field" % (len(can_rows), os.path.basename(want_csv)))
    if args.dbc:
        kv = dict(w.split("=", 1) for w in config_words if "=" in w)
        r = run([args.dbc_python or sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "dbc_check.py"),
                 args.dbc, uart + ".candump", want_csv, "--window-samples", kv.get("window", "10000"),
                 "--sample-rate", kv.get("fs", "1000000")])
        print(r.stdout.strip())

if __name__ == "__main__":
    main()
