#!/usr/bin/env python3
"""Decodes a candump log with firmware/can/vlp.dbc through real clients —
python-can's candump reader and cantools' strict decoder — and checks every
window's signals against a replay CSV: the DBC describes what the firmware
sends. Strict: every frame of the log must be a DBC message (standard id,
FD or classic as declared, exactly the declared length), decode with no
truncation or excess, and every emitter row of the CSV must be met once.

  dbc_check.py DBC CANDUMP CSV [--window-samples N --sample-rate FS]

With --window-samples/--sample-rate the log's timestamps are checked too:
nondecreasing, and each window's header frame sent no earlier than the
capture time of its window's end (the host board stamps capture time).
Runs under the project's .venv python (cantools 45.1.0, python-can 4.6.1).
"""
import argparse
import csv
import sys

import can
import cantools


def fail(message):
    sys.exit("FAIL: dbc_check: " + message)


def frames(path):
    reader = can.CanutilsLogReader(path)
    for n, msg in enumerate(reader, 1):
        yield n, msg


def check(dbc_path, candump, rows, window_samples=None, sample_rate=None):
    """Returns (emitter rows compared, frames decoded)."""
    db = cantools.database.load_file(dbc_path, strict=True)
    by_key = {(int(r["window"]), int(r["emitter"])): r for r in rows}
    seen = set()
    ids = {}
    window, slots, num_slots = None, {}, 0
    last_time = None
    decoded = 0

    def compare(where, win, slot_id, x, y, amp, snr, flags):
        key = (win, slot_id)
        if key not in by_key:
            fail("%s: window %d emitter %d is not in the CSV" % (where, win, slot_id))
        if key in seen:
            fail("%s: window %d emitter %d decoded twice" % (where, win, slot_id))
        seen.add(key)
        r = by_key[key]
        # Scaled values against the CSV's exact decimal forms.
        got = (round(x, 6), round(y, 6), round(amp, 8), round(snr, 2), int(flags))
        want = (float(r["x_mm"]), float(r["y_mm"]), float(r["amplitude"]), float(r["snr_db"]), int(r["flags"]))
        if abs(got[0] - want[0]) > 5e-7 or abs(got[1] - want[1]) > 5e-7 or abs(got[2] - want[2]) > 5e-7 \
                or abs(got[3] - want[3]) > 5e-3 or got[4] != want[4]:
            fail("%s: window %d emitter %d: DBC gives %s, CSV %s" % (where, win, slot_id, got, want))

    for n, msg in frames(candump):
        where = "%s line %d" % (candump, n)
        if msg.is_error_frame or msg.is_remote_frame or msg.is_extended_id:
            fail("%s: the firmware sends only standard data frames" % where)
        try:
            m = db.get_message_by_frame_id(msg.arbitration_id)
        except KeyError:
            fail("%s: id 0x%03X is not in %s" % (where, msg.arbitration_id, dbc_path))
        if m.is_fd != msg.is_fd:
            fail("%s: %s is %s in the DBC, sent as %s" % (where, m.name, "FD" if m.is_fd else "classic",
                                                         "FD" if msg.is_fd else "classic"))
        if len(msg.data) != m.length:
            fail("%s: %s is %d bytes in the DBC, sent %d" % (where, m.name, m.length, len(msg.data)))
        try:
            s = m.decode(bytes(msg.data), decode_choices=False, allow_truncated=False, allow_excess=False)
        except Exception as e:  # cantools' DecodeError and friends: name the frame
            fail("%s: cantools rejects %s: %s" % (where, m.name, e))
        decoded += 1
        if last_time is not None and msg.timestamp < last_time:
            fail("%s: timestamp %.6f before the previous %.6f" % (where, msg.timestamp, last_time))
        last_time = msg.timestamp
        name = m.name
        if name == "VLP_ConfigEmitter":
            ids[int(s["Slot"])] = int(s["EmitterId"])
        elif name == "VLP_FdConfig":
            ids = {k: int(s["Emitter%dId" % k]) for k in range(int(s["NumEmitters"]))}
        elif name in ("VLP_Window", "VLP_FdWindow"):
            window = int(s["WindowIndex"])
            num_slots = int(s["NumEmitters"])
            slots = {}
            if window_samples:
                end = (window + 1) * window_samples / sample_rate
                if msg.timestamp + 1e-6 < end:
                    fail("%s: window %d sent at %.6f s, before its capture ended (%.6f s)"
                         % (where, window, msg.timestamp, end))
        elif name.startswith("VLP_Position"):
            slots[int(name[-1])] = (s["X"], s["Y"])
        elif name.startswith("VLP_Quality"):
            k = int(name[-1])
            if k >= num_slots or k not in slots:
                fail("%s: %s without its window header or position" % (where, name))
            x, y = slots[k]
            compare(where, window, ids[k], x, y, s["Amplitude"], s["Snr"], s["Flags"])
        elif name == "VLP_FdEmitters":
            first, count = int(s["FirstSlot"]), int(s["Count"])
            if first + count > num_slots:
                fail("%s: slots %d..%d of a %d-emitter window" % (where, first, first + count - 1, num_slots))
            for i in range(count):
                if ids.get(first + i) != int(s["Slot%dId" % i]):
                    fail("%s: slot %d carries emitter %d, the config says %s"
                         % (where, first + i, int(s["Slot%dId" % i]), ids.get(first + i)))
                compare(where, window, int(s["Slot%dId" % i]), s["Slot%dX" % i], s["Slot%dY" % i],
                        s["Slot%dAmplitude" % i], s["Slot%dSnr" % i], s["Slot%dFlags" % i])
    missing = set(by_key) - seen
    if missing:
        fail("%d CSV rows not in the log, first %s" % (len(missing), sorted(missing)[0]))
    return len(seen), decoded


def main():
    p = argparse.ArgumentParser()
    p.add_argument("dbc")
    p.add_argument("candump")
    p.add_argument("csv")
    p.add_argument("--window-samples", type=int)
    p.add_argument("--sample-rate", type=int)
    a = p.parse_args()
    with open(a.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail("%s: no rows" % a.csv)
    n, decoded = check(a.dbc, a.candump, rows, a.window_samples, a.sample_rate)
    print("PASS: cantools %s decoded all %d frames of %s strictly; %d emitter rows equal the CSV"
          % (cantools.__version__, decoded, a.candump, n))


if __name__ == "__main__":
    main()
