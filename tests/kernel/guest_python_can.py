"""A real client on the other side of vcan0 (tests/kernel, in the VM):
python-can (socketcan interface) sends frames that cantools encodes from
firmware/can/vlp.dbc — an FD description, windows alternating FD and
classic, then a classic description and more windows — while a second
python-can bus records them (python-can's candump writer). `vlp decode
--candump` of the recording must print exactly the values cantools decodes
from the same frames, and warn about nothing.

  guest_python_can.py DBC VLP
"""
import subprocess
import sys
import time

import can
import cantools

dbc, vlp = sys.argv[1], sys.argv[2]
db = cantools.database.load_file(dbc, strict=True)
FS, N = 100000, 4096
EMITTERS = [(11, 6000500), (12, 8000000), (13, 10000250)]  # id, mHz
frames = []  # (message, raw signals)


def add(name, **signals):
    m = db.get_message_by_name(name)
    raw = {s.name: 0 for s in m.signals}  # padding slots stay 0
    raw.update(signals)
    frames.append((m, raw))


def emitter(w, k):
    return dict(x=(-1) ** k * (1234567 + 1000 * w + k), y=-89 - 7 * w, amp=256 * (900 + w) + k, snr=4500 - w,
                flags=(w + k) % 3)


def fd_config(seq):
    signals = dict(Version=1, Type=1, NumEmitters=3, Sequence=seq, SampleRate=FS, WindowSamples=N, Method=1)
    for k, (i, f) in enumerate(EMITTERS):
        signals["Emitter%dId" % k], signals["Emitter%dFrequency" % k] = i, f
    add("VLP_FdConfig", **signals)


def classic_config():
    add("VLP_Config", SampleRate=FS, WindowSamples=N)
    for k, (i, f) in enumerate(EMITTERS):
        add("VLP_ConfigEmitter", Slot=k, NumEmitters=3, Method=1, EmitterId=i, Frequency=f)


def window(w, seq, fd):
    counters = dict(OverrunsTotal=0, ClippedSamples=w, MissingSamples=0, DroppedFrames=0)
    if fd:
        add("VLP_FdWindow", Version=1, Type=2, NumEmitters=3, Sequence=seq, WindowIndex=w, **counters)
        for first, count in ((0, 2), (2, 1)):  # 2 records, then 1: both padded to the DBC's 64 bytes
            signals = dict(Sequence=seq, FirstSlot=first, Count=count)
            for i in range(count):
                e = emitter(w, first + i)
                signals.update({"Slot%dId" % i: EMITTERS[first + i][0], "Slot%dX" % i: e["x"], "Slot%dY" % i: e["y"],
                                "Slot%dAmplitude" % i: e["amp"], "Slot%dSnr" % i: e["snr"], "Slot%dFlags" % i: e["flags"]})
            add("VLP_FdEmitters", **signals)
        return
    add("VLP_Window", WindowIndex=w, Sequence=seq, NumEmitters=3)
    add("VLP_Counters", OverrunsTotal=0, DroppedFrames=0)
    add("VLP_Samples", ClippedSamples=w, MissingSamples=0)
    for k in range(3):
        e = emitter(w, k)
        add("VLP_Position%d" % k, X=e["x"], Y=e["y"])
        add("VLP_Quality%d" % k, Amplitude=e["amp"], Snr=e["snr"], Flags=e["flags"], SequenceLow=seq & 0xFF)


seq = 0
fd_config(seq)
seq += 1
for w in range(6):
    window(w, seq, w % 2 == 0)
    seq += 1
classic_config()
seq += 1  # the classic description takes a number it cannot carry
for w in range(6, 12):
    window(w, seq, w % 2 == 1)
    seq += 1

recorder = can.Bus(interface="socketcan", channel="vcan0", fd=True)
sender = can.Bus(interface="socketcan", channel="vcan0", fd=True)
sent = []
for m, raw in frames:
    data = m.encode(raw, scaling=False, strict=True)
    msg = can.Message(arbitration_id=m.frame_id, is_extended_id=False, is_fd=m.is_fd, bitrate_switch=m.is_fd,
                      data=data)
    sender.send(msg)
    sent.append((m, bytes(data)))
    time.sleep(0.002)
log = "/tmp/python_can.log"
with can.CanutilsLogWriter(log, channel="vcan0") as writer:
    for _ in sent:
        got = recorder.recv(timeout=10)
        if got is None:
            sys.exit("FAIL: the recorder missed frames")
        writer.on_message_received(got)
sender.shutdown()
recorder.shutdown()

# What the DBC says each window's rows are, printed as `vlp decode` prints them.
ids = {}
# (docs/impact-rows.md: the impact columns)
want = ["window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude,snr_db,flags,first_sample,clipped_samples,"
        "missing_samples,overruns_total"]
freq = {}
pending = {}
counters = {}
for m, data in sent:
    s = m.decode(data, decode_choices=False, allow_truncated=False, allow_excess=False)
    if m.name == "VLP_FdConfig":
        for k in range(int(s["NumEmitters"])):
            ids[k] = int(s["Emitter%dId" % k])
            freq[ids[k]] = s["Emitter%dFrequency" % k]
    elif m.name == "VLP_ConfigEmitter":
        ids[int(s["Slot"])] = int(s["EmitterId"])
        freq[int(s["EmitterId"])] = s["Frequency"]
    elif m.name in ("VLP_Window", "VLP_FdWindow"):
        w = int(s["WindowIndex"])
        rows = {}
        pending[w] = rows
        counters[w] = {}
        if m.name == "VLP_FdWindow":
            counters[w] = {k: int(s[k]) for k in ("ClippedSamples", "MissingSamples", "OverrunsTotal")}
    elif m.name == "VLP_Counters":
        counters[w]["OverrunsTotal"] = int(s["OverrunsTotal"])
    elif m.name == "VLP_Samples":
        counters[w].update(ClippedSamples=int(s["ClippedSamples"]), MissingSamples=int(s["MissingSamples"]))
    elif m.name.startswith("VLP_Position"):
        rows[int(m.name[-1])] = [s["X"], s["Y"]]
    elif m.name.startswith("VLP_Quality"):
        rows[int(m.name[-1])] += [s["Amplitude"], s["Snr"], int(s["Flags"])]
    elif m.name == "VLP_FdEmitters":
        for i in range(int(s["Count"])):
            rows[int(s["FirstSlot"]) + i] = [s["Slot%dX" % i], s["Slot%dY" % i], s["Slot%dAmplitude" % i],
                                             s["Slot%dSnr" % i], int(s["Slot%dFlags" % i])]
for w, rows in pending.items():
    for k in range(3):
        x, y, amp, snr, flags = rows[k]
        c = counters[w]
        want.append("%d,%.9f,%d,%.3f,%.6f,%.6f,%.8f,%.2f,%d,%d,%d,%d,%d" % (
            w, w * N / FS, ids[k], freq[ids[k]], x, y, amp, snr, flags, w * N, c["ClippedSamples"],
            c["MissingSamples"], c["OverrunsTotal"]))

r = subprocess.run([vlp, "decode", "--candump", log], capture_output=True, text=True)
got = r.stdout.splitlines()
print("python-can %s, cantools %s: %d frames sent (%d FD)" % (can.__version__, cantools.__version__, len(sent),
                                                              sum(m.is_fd for m, _ in sent)))
if r.returncode != 0 or r.stderr:
    sys.exit("FAIL: vlp decode exited %d: %s" % (r.returncode, r.stderr))
if got != want:
    for a, b in zip(want, got):
        if a != b:
            print("DBC:  " + a + "\nvlp:  " + b)
            break
    sys.exit("FAIL: vlp decode (%d lines) differs from the DBC (%d lines)" % (len(got), len(want)))
print("PASS: vlp decode prints the %d rows the DBC decodes, field for field" % (len(want) - 1))
