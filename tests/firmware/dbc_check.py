"""Decodes a candump log with firmware/can/vlp.dbc (a small DBC reader:
BO_/SG_ lines, little-endian signals) and checks every window's signals
against the replay CSV rows: the DBC describes what the encoder sends."""
import re


def read_dbc(path):
    messages, current = {}, None
    for line in open(path):
        m = re.match(r"BO_ (\d+) (\w+): (\d+)", line)
        if m:
            current = {"name": m.group(2), "signals": {}}
            messages[int(m.group(1))] = current
            continue
        m = re.match(r"\s*SG_ (\w+) : (\d+)\|(\d+)@1([+-]) \(([^,]+),([^)]+)\)", line)
        if m and current is not None:
            current["signals"][m.group(1)] = (int(m.group(2)), int(m.group(3)), m.group(4) == "-",
                                              float(m.group(5)), float(m.group(6)))
    return messages


def decode(message, data):
    raw = int.from_bytes(data, "little")
    out = {}
    for name, (start, length, signed, factor, offset) in message["signals"].items():
        if start + length > 8 * len(data):
            continue
        v = (raw >> start) & ((1 << length) - 1)
        if signed and v >> (length - 1):
            v -= 1 << length
        out[name] = v * factor + offset
    return out


def frames(candump):
    for line in open(candump):
        m = re.search(r"\s([0-9A-Fa-f]+)##?([0-9A-Fa-f]*)$", line.strip())
        if not m:
            continue
        ident, payload = m.group(1), m.group(2)
        fd = "##" in line
        if fd:
            payload = payload[1:]  # the FD flags nibble
        yield int(ident, 16), bytes.fromhex(payload)


def check(dbc_path, candump, rows):
    """Returns the number of emitter rows compared; raises on a mismatch."""
    dbc = read_dbc(dbc_path)
    by_key = {(int(r["window"]), int(r["emitter"])): r for r in rows}
    ids = {}
    window, slots = None, {}
    compared = 0

    def compare(win, slot_id, x, y, amp, snr, flags):
        nonlocal compared
        r = by_key[(win, slot_id)]
        got = (round(x, 6), round(y, 6), round(amp, 8), round(snr, 2), int(flags))
        want = (float(r["x_mm"]), float(r["y_mm"]), float(r["amplitude"]), float(r["snr_db"]), int(r["flags"]))
        if abs(got[0] - want[0]) > 5e-7 or abs(got[1] - want[1]) > 5e-7 or abs(got[2] - want[2]) > 5e-7 \
                or abs(got[3] - want[3]) > 5e-3 or got[4] != want[4]:
            raise AssertionError("window %d emitter %d: DBC gives %s, CSV %s" % (win, slot_id, got, want))
        compared += 1

    for ident, data in frames(candump):
        if ident not in dbc:
            continue
        m = dbc[ident]
        s = decode(m, data)
        name = m["name"]
        if name == "VLP_ConfigEmitter":
            ids[int(s["Slot"])] = int(s["EmitterId"])
        elif name == "VLP_FdConfig":
            for k in range(int(s["NumEmitters"])):
                ids[k] = int(s["Emitter%dId" % k])
        elif name in ("VLP_Window", "VLP_FdWindow"):
            window = int(s["WindowIndex"])
            slots = {}
        elif name.startswith("VLP_Position"):
            slots[int(name[-1])] = (s["X"], s["Y"])
        elif name.startswith("VLP_Quality"):
            k = int(name[-1])
            x, y = slots[k]
            compare(window, ids[k], x, y, s["Amplitude"], s["Snr"], s["Flags"])
        elif name == "VLP_FdEmitters":
            for i in range(int(s["Count"])):
                compare(window, int(s["Slot%dId" % i]), s["Slot%dX" % i], s["Slot%dY" % i],
                        s["Slot%dAmplitude" % i], s["Slot%dSnr" % i], s["Slot%dFlags" % i])
    return compared
