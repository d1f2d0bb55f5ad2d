#!/usr/bin/env python3
"""`vlp live --mavlink` end to end, with pymavlink as the receiving client.

A recorded run (make_mavlink_recording: a candump log of WINDOWS window reports
of the live tests' known poses, window NO_FIX with every emitter flagged) is fed through
a FIFO, one window every PACE_S seconds, to `vlp live --candump-file FIFO
--mavlink URL`. The client reads the link's raw bytes and checks, per case
(udpout + ODOMETRY, udp + VISION_POSITION_ESTIMATE with system id 42, serial
over a pseudo-terminal + ODOMETRY in local_ned):
  - every frame is MAVLink 2, unsigned, with a valid CRC (pymavlink's parser),
    from our system id and component 197;
  - one position message per located window of the fixes CSV, none for the
    window without a fix;
  - position equal to the CSV's (turned to NED here) to 1 um, time_usec the
    middle of the CSV's capture interval to the us, attitude against
    pymavlink's own Euler -> quaternion, the covariance's diagonal against the
    CSV's sigmas, quality;
  - HEARTBEAT every 1 s +- 10 %;
  - a TIMESYNC request (tc1 = 0) answered: ts1 echoed, tc1 our clock.
And a bad --mavlink URL is one line, exit 2.
"""
import binascii
import argparse
import csv
import math
import os
import pty
import select
import socket
import subprocess
import sys
import threading
import time
import tty

from pymavlink.dialects.v20 import common as mavlink2
from pymavlink.quaternion import Quaternion

WINDOWS = 10
NO_FIX = 4
PACE_S = 0.3
COMPONENT = mavlink2.MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)


def free_udp_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class Client:
    """The autopilot's end: raw frames with their arrival times, and a way to send."""

    def __init__(self, case):
        self.case = case
        self.frames = []  # (monotonic time, bytes)
        self.buffer = b""
        self.errors = []
        self.stop = threading.Event()
        self.peer = None
        if case == "udpout":  # vlp sends to us: we listen
            self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            self.sock.bind(("127.0.0.1", 0))
            self.url = "udpout:127.0.0.1:%d" % self.sock.getsockname()[1]
        elif case == "udp":  # vlp listens: we send to it first
            self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            self.peer = ("127.0.0.1", free_udp_port())
            self.url = "udp:127.0.0.1:%d" % self.peer[1]
        else:
            self.master, slave = pty.openpty()
            tty.setraw(slave)
            self.slave_name = os.ttyname(slave)
            self.slave = slave  # kept open: the pty lives while vlp opens and closes it
            self.url = "serial:%s:115200" % self.slave_name
        self.thread = threading.Thread(target=self.read, daemon=True)
        self.thread.start()

    def fileno(self):
        return self.master if self.case == "serial" else self.sock.fileno()

    def read(self):
        while not self.stop.is_set():
            ready, _, _ = select.select([self.fileno()], [], [], 0.05)
            if not ready:
                continue
            now = time.monotonic()
            try:
                if self.case == "serial":
                    data = os.read(self.master, 4096)
                else:
                    data, address = self.sock.recvfrom(4096)
                    if self.case == "udpout":
                        self.peer = address
            except OSError:
                continue  # pty: no one has the slave open (EIO); udp: ICMP
            if self.case == "serial":
                self.buffer += data
                self.split(now)
            else:
                self.buffer = data
                self.split(now)
                if self.buffer:
                    self.errors.append("a datagram that is not whole frames: %r" % self.buffer)
                    self.buffer = b""

    def split(self, now):
        """Whole MAVLink 2 frames off the front of the buffer; anything else is an error."""
        while self.buffer:
            if self.buffer[0] != 0xFD:
                self.errors.append("byte %#x where a MAVLink 2 frame should start" % self.buffer[0])
                self.buffer = self.buffer[1:]
                continue
            if len(self.buffer) < 10:
                return
            length, incompat = self.buffer[1], self.buffer[2]
            size = 10 + length + 2 + (13 if incompat & 1 else 0)
            if len(self.buffer) < size:
                return
            self.frames.append((now, self.buffer[:size]))
            self.buffer = self.buffer[size:]

    def send(self, data):
        if self.case == "serial":
            os.write(self.master, data)
        elif self.peer is not None:
            self.sock.sendto(data, self.peer)

    def close(self):
        self.stop.set()
        self.thread.join()
        if self.case == "serial":
            os.close(self.master)
            os.close(self.slave)
        else:
            self.sock.close()


def parse(frames, sysid):
    """pymavlink's strict parser on each frame: (time, message) pairs."""
    out = []
    for t, frame in frames:
        check(frame[2] == 0, "incompat_flags %#x: a signed frame" % frame[2])
        mav = mavlink2.MAVLink(None, srcSystem=255, srcComponent=190)
        mav.robust_parsing = False
        try:
            messages = mav.parse_buffer(frame)
        except mavlink2.MAVError as e:
            check(False, "frame %s: %s" % (frame.hex(), e))
            continue
        check(messages is not None and len(messages) == 1, "frame %s is not one message" % frame.hex())
        for m in messages or []:
            h = m.get_header()
            check(h.srcSystem == sysid and h.srcComponent == COMPONENT,
                  "%s from %d/%d, not %d/%d" % (m.get_type(), h.srcSystem, h.srcComponent, sysid, COMPONENT))
            check(not m.get_signed(), "%s is signed" % m.get_type())
            out.append((t, m))
    return out


def read_fixes(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def located(row):
    return row["status"] == "ok" or row["status"].startswith("excluded:")


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def expected_pose(row, ned_csv=False):
    """The CSV's site pose as MAVLink's local NED / body FRD (docs/mavlink.md); with ned_csv (--frames with
    axes = "ned") the CSV is already NED / FRD and is sent as it is."""
    d = math.radians
    if ned_csv:
        return {
            "x": float(row["x_mm"]) / 1000, "y": float(row["y_mm"]) / 1000, "z": float(row["z_mm"]) / 1000,
            "roll": d(float(row["roll_deg"])), "pitch": d(float(row["pitch_deg"])), "yaw": wrap(d(float(row["yaw_deg"]))),
            "var": {0: (float(row["sigma_x_mm"]) / 1000) ** 2, 6: (float(row["sigma_y_mm"]) / 1000) ** 2,
                    11: (float(row["sigma_z_mm"]) / 1000) ** 2, 20: d(float(row["sigma_yaw_deg"])) ** 2},
            "time_usec": (int(row["t_host_ns"]) + (int(row["t_host_end_ns"]) - int(row["t_host_ns"])) // 2) // 1000,
            "quality": int(row["quality"]),
        }
    return {
        "x": float(row["y_mm"]) / 1000, "y": float(row["x_mm"]) / 1000, "z": -float(row["z_mm"]) / 1000,
        "roll": d(float(row["roll_deg"])), "pitch": -d(float(row["pitch_deg"])),
        "yaw": wrap(math.pi / 2 - d(float(row["yaw_deg"]))),
        # Diagonal (m^2, rad^2): north = site y, east = site x; the CSV has no roll/pitch sigma.
        "var": {0: (float(row["sigma_y_mm"]) / 1000) ** 2, 6: (float(row["sigma_x_mm"]) / 1000) ** 2,
                11: (float(row["sigma_z_mm"]) / 1000) ** 2, 20: d(float(row["sigma_yaw_deg"])) ** 2},
        "time_usec": (int(row["t_host_ns"]) + (int(row["t_host_end_ns"]) - int(row["t_host_ns"])) // 2) // 1000,
        "quality": int(row["quality"]) if "quality" in row and row["quality"] != "" else 0,
    }


def close(a, b, tol):
    return abs(a - b) <= tol


def run_case(args, case, message, sysid, frame, chunks, calib, frames_toml=None, link=None):
    """link: the transport (the case's name unless given): udpout, udp or serial."""
    print("case %s %s sysid %d %s" % (case, message, sysid, frame), file=sys.stderr)
    work = os.path.join(args.work, case)
    os.makedirs(work, exist_ok=True)
    fifo = os.path.join(work, "frames.fifo")
    if os.path.exists(fifo):
        os.unlink(fifo)
    os.mkfifo(fifo)
    fixes_path = os.path.join(work, "fixes.csv")
    client = Client(link or case)
    cmd = [args.vlp, "live", "--candump-file", fifo, "--calib", calib, "--out", fixes_path, "--mavlink", client.url,
           "--mavlink-message", message]
    if sysid != 1:
        cmd += ["--mavlink-sysid", str(sysid)]
    if frame != "local_frd":
        cmd += ["--mavlink-frame", frame]
    if frames_toml:
        cmd += ["--frames", frames_toml]
    stderr_path = os.path.join(work, "stderr.txt")
    with open(stderr_path, "w") as err:
        vlp = subprocess.Popen(cmd, stderr=err)
        # Read-write: never blocks, never EPIPE while vlp checks the input and then opens it.
        with os.fdopen(os.open(fifo, os.O_RDWR), "w") as feed:
            feed.write(chunks[0])  # the stream config
            feed.flush()
            # A TIMESYNC request, repeated until answered (udp: vlp learns where we are from it).
            deadline = time.monotonic() + 5
            ts1 = time.time_ns()
            answered = False
            while time.monotonic() < deadline and not answered:
                client.send(mavlink2.MAVLink_timesync_message(0, ts1).pack(
                    mavlink2.MAVLink(None, srcSystem=1, srcComponent=1)))
                time.sleep(0.1)
                answered = any(m.get_type() == "TIMESYNC" for _, m in parse(list(client.frames), sysid))
            sent_ns = time.time_ns()
            for chunk in chunks[1:]:
                feed.write(chunk)
                feed.flush()
                time.sleep(PACE_S)
        rc = vlp.wait(timeout=30)
    time.sleep(0.2)
    client.close()
    stderr = open(stderr_path).read()
    check(rc == 0, "%s: vlp exit %d: %s" % (case, rc, stderr))
    check(not client.errors, "%s: %s" % (case, client.errors[:3]))
    messages = parse(client.frames, sysid)

    rows = read_fixes(fixes_path)
    check(len(rows) == WINDOWS, "%s: %d fixes CSV rows, want %d" % (case, len(rows), WINDOWS))
    want = [expected_pose(r, frames_toml is not None) for r in rows if located(r)]
    check([int(r["window"]) for r in rows if not located(r)] == [NO_FIX],
          "%s: windows without a fix %s, want [%d]" % (case, [r["window"] for r in rows if not located(r)], NO_FIX))

    name = "ODOMETRY" if message == "odometry" else "VISION_POSITION_ESTIMATE"
    got = [m for _, m in messages if m.get_type() == name]
    check(len(got) == len(want), "%s: %d %s, want one per located window (%d)" % (case, len(got), name, len(want)))
    # docs/mavlink.md: the low byte of the CRC-16/CCITT-FALSE of calib.toml, then frames.toml.
    site = b""
    for path in [calib] + ([frames_toml] if frames_toml else []):
        with open(path, "rb") as f:
            site += f.read()
    reset = binascii.crc_hqx(site, 0xFFFF) & 0xFF
    for i, (m, w) in enumerate(zip(got, want)):
        at = "%s: %s %d: " % (case, name, i)
        t = m.time_usec if name == "ODOMETRY" else m.usec
        check(t == w["time_usec"], at + "time %d, want %d" % (t, w["time_usec"]))
        for k in ("x", "y", "z"):
            check(close(getattr(m, k), w[k], 1e-6), at + "%s %.9f, want %.9f" % (k, getattr(m, k), w[k]))
        cov = m.pose_covariance if name == "ODOMETRY" else m.covariance
        for index, var in w["var"].items():
            check(close(cov[index], var, 1e-3 * var + 1e-12), at + "covariance[%d] %g, want %g" % (index, cov[index], var))
        if name == "ODOMETRY":
            q = Quaternion([w["roll"], w["pitch"], w["yaw"]]).q  # pymavlink's own conversion
            sign = 1 if q[0] * m.q[0] + q[1] * m.q[1] + q[2] * m.q[2] + q[3] * m.q[3] >= 0 else -1
            check(all(close(m.q[k], sign * q[k], 1e-5) for k in range(4)), at + "q %s, want %s" % (list(m.q), list(q)))
            frame_id = mavlink2.MAV_FRAME_LOCAL_NED if frame == "local_ned" else mavlink2.MAV_FRAME_LOCAL_FRD
            check(m.frame_id == frame_id and m.child_frame_id == mavlink2.MAV_FRAME_BODY_FRD,
                  at + "frames %d/%d" % (m.frame_id, m.child_frame_id))
            check(m.estimator_type == mavlink2.MAV_ESTIMATOR_TYPE_VISION and m.reset_counter == reset,
                  at + "estimator %d reset %d, want %d" % (m.estimator_type, m.reset_counter, reset))
            check(m.quality == w["quality"], at + "quality %d, want %d" % (m.quality, w["quality"]))
            check(all(math.isnan(v) for v in (m.vx, m.vy, m.vz, m.rollspeed, m.pitchspeed, m.yawspeed)),
                  at + "velocity not NaN")
            check(math.isnan(m.velocity_covariance[0]), at + "velocity covariance not unknown")
        else:
            for k in ("roll", "pitch", "yaw"):
                check(close(wrap(getattr(m, k) - w[k]), 0, 1e-5), at + "%s %.7f, want %.7f" % (k, getattr(m, k), w[k]))
            check(m.reset_counter == reset, at + "reset_counter %d, want %d" % (m.reset_counter, reset))
    other = "VISION_POSITION_ESTIMATE" if name == "ODOMETRY" else "ODOMETRY"
    check(not any(m.get_type() == other for _, m in messages), "%s: %s sent too" % (case, other))

    beats = [t for t, m in messages if m.get_type() == "HEARTBEAT"]
    check(len(beats) >= 3, "%s: %d heartbeats" % (case, len(beats)))
    gaps = [b - a for a, b in zip(beats, beats[1:])]
    check(all(0.9 <= g <= 1.1 for g in gaps), "%s: heartbeat intervals %s" % (case, ["%.3f" % g for g in gaps]))
    for _, m in messages:
        if m.get_type() == "HEARTBEAT":
            check(m.type == mavlink2.MAV_TYPE_ONBOARD_CONTROLLER and m.autopilot == mavlink2.MAV_AUTOPILOT_INVALID
                  and m.mavlink_version == 3, "%s: heartbeat %s" % (case, m))
            break

    replies = [m for _, m in messages if m.get_type() == "TIMESYNC"]
    check(len(replies) >= 1, "%s: TIMESYNC not answered" % case)
    for m in replies:
        check(m.ts1 == ts1, "%s: TIMESYNC ts1 %d, want %d echoed" % (case, m.ts1, ts1))
        check(ts1 <= m.tc1 <= sent_ns, "%s: TIMESYNC tc1 %d not our clock when asked (%d..%d)" % (case, m.tc1, ts1, sent_ns))

    summary = [l for l in stderr.splitlines() if l.startswith("vlp live: mavlink ")]
    check(len(summary) == 1, "%s: no mavlink summary line: %s" % (case, stderr))
    if summary:
        check("%d %s sent (1 windows without a fix not sent)" % (len(want), name) in summary[0] and
              " 0 failed sends" in summary[0] and " 0 fixes dropped" in summary[0],
              "%s: summary %s" % (case, summary[0]))
    print("  %d %s, %d heartbeats, %d TIMESYNC replies" % (len(got), name, len(beats), len(replies)), file=sys.stderr)


def bad_urls(args, calib, log):
    for url, problem in [("tcp:127.0.0.1:5760", "unknown link"), ("udp:127.0.0.1", "expected udp:HOST:PORT"),
                         ("udpout:127.0.0.1:99999", "port \"99999\" is not a number 1..65535"),
                         ("serial:/dev/ttyUSB0:fast", "baud rate \"fast\" is not a whole number > 0"),
                         ("serial:/nonexistent/tty:115200", "no such serial device")]:
        p = subprocess.run([args.vlp, "live", "--candump-file", log, "--calib", calib, "--mavlink", url],
                           capture_output=True, text=True)
        lines = [l for l in p.stderr.splitlines() if not l.startswith("vlp live: note: ")]
        check(p.returncode == 2 and len(lines) == 1 and lines[0].startswith("vlp: error: --mavlink: ") and problem in lines[0]
              and p.stdout == "", "bad URL %s: exit %d, stderr %r, stdout %r" % (url, p.returncode, p.stderr, p.stdout))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--vlp", required=True)
    parser.add_argument("--make-recording", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    subprocess.run([args.make_recording, args.work, str(WINDOWS), str(NO_FIX)], check=True)
    calib = os.path.join(args.work, "calib.toml")
    log = os.path.join(args.work, "run.log")
    # One chunk per candump timestamp: the stream config, then each window's frames.
    chunks = []
    last = None
    for line in open(log):
        stamp = line.split(")")[0]
        if stamp != last:
            chunks.append("")
            last = stamp
        chunks[-1] += line
    assert len(chunks) == WINDOWS + 1, len(chunks)
    start = time.monotonic()
    bad_urls(args, calib, log)
    run_case(args, "udpout", "odometry", 1, "local_frd", chunks, calib)
    run_case(args, "udp", "vision_position_estimate", 42, "local_frd", chunks, calib)
    run_case(args, "serial", "odometry", 1, "local_ned", chunks, calib)
    # --frames with NED output axes, an offset origin, a yaw and a lever arm: the body pose goes out as it is.
    frames_toml = os.path.join(args.work, "frames.toml")
    with open(frames_toml, "w") as f:
        f.write('[output]\naxes = "ned"\norigin_site_mm = [250.0, -400.0, 0.0]\nyaw_deg = 30.0\n'
                '[mount]\nlever_arm_mm = [120.0, 0.0, 45.0]\nrotation_deg = [0.0, 0.0, 0.0]\n')
    run_case(args, "frames", "odometry", 1, "local_ned", chunks, calib, frames_toml, link="udpout")
    print("mavlink_live_test: %.1f s, %d failures" % (time.monotonic() - start, len(failures)), file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
