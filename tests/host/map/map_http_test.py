#!/usr/bin/env python3
"""`vlp live --http` over HTTP (urllib, standard library only), on a recorded run:

- every fix event equals its line of the fixes CSV (columns read by name;
  a window without a position has null pose fields), the events are
  numbered 1..N, `end` names N, and a stream resumed with Last-Event-ID
  sends the rest only;
- each event's rows are the rows `vlp decode --format jsonl --counters`
  gives for that window, and the counters the recording's gap, overrun and
  flags;
- the `site` event lists calib.toml's emitters;
- the keys of every event object are the fields docs/live-map.md lists;
- read-only: POST/PUT/DELETE 405 (Allow: GET, HEAD), unknown paths 404, a
  foreign Host 403; HEAD works; the page names nothing outside the server;
- the listening socket is on 127.0.0.1 (/proc/net/tcp), also with --http-bind;
- bad --http values are one-line errors with exit status 2.

usage: map_http_test.py VLP MAP_RECORDING DOCS_LIVE_MAP_MD
"""

import csv
import io
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time
import tomllib
import urllib.error
import urllib.request

VLP, RECORDING, DOC = sys.argv[1:4]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)


def start_live(args, linger_s=30):
    """Starts `vlp live ARGS --http ... --http-linger-s`; returns (process, url)."""
    process = subprocess.Popen([VLP, "live"] + args + ["--http-linger-s", str(linger_s)],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 30
    lines = []
    while time.monotonic() < deadline:
        line = process.stderr.readline()
        if not line:
            break
        lines.append(line)
        m = re.match(r"vlp live: map: (http://\S+/)$", line.strip())
        if m:
            return process, m.group(1), lines
    process.kill()
    raise SystemExit("vlp live printed no map URL: " + "".join(lines))


def read_events(url, headers=None, timeout=30):
    """The /events stream until `end` (or EOF): [(event, id, data dict)]."""
    request = urllib.request.Request(url + "events", headers=headers or {})
    events = []
    with urllib.request.urlopen(request, timeout=timeout) as response:
        check(response.headers.get("Content-Type", "").startswith("text/event-stream"), "events content type")
        name, ident, data = None, None, []
        for raw in response:
            line = raw.decode().rstrip("\n")
            if line == "":
                if data:
                    events.append((name or "message", ident, json.loads("\n".join(data))))
                    if name == "end":
                        break
                name, ident, data = None, None, []
            elif line.startswith(":"):
                continue
            else:
                field, _, value = line.partition(":")
                value = value[1:] if value.startswith(" ") else value
                if field == "event":
                    name = value
                elif field == "id":
                    ident = value
                elif field == "data":
                    data.append(value)
    return events


def request(url, method="GET", headers=None):
    try:
        with urllib.request.urlopen(urllib.request.Request(url, method=method, headers=headers or {}),
                                    timeout=10) as r:
            return r.status, dict(r.headers), r.read()
    except urllib.error.HTTPError as e:
        return e.code, dict(e.headers), e.read()


def listening_addresses(port):
    """Local addresses (hex, as /proc/net/tcp[6] writes them) listening on port."""
    found = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        if not os.path.exists(table):
            continue
        with open(table) as f:
            next(f)
            for row in f:
                fields = row.split()
                address, hex_port = fields[1].split(":")
                if int(hex_port, 16) == port and fields[3] == "0A":  # TCP_LISTEN
                    found.append(address)
    return found


def doc_tables(path):
    """{heading: [field names]} of docs/live-map.md's field tables."""
    tables, heading = {}, None
    with open(path) as f:
        for line in f:
            if line.startswith("### "):
                heading = line[4:].strip()
            m = re.match(r"^\| `([a-z0-9_]+)` \|", line)
            if m and heading:
                tables.setdefault(heading, []).append(m.group(1))
    return tables


def number_or_none(text):
    if text == "" or text.lower() == "nan":
        return None
    return float(text)


with tempfile.TemporaryDirectory(prefix="vlp-map-http-") as tmp:
    windows = int(subprocess.run([RECORDING, tmp], check=True, capture_output=True, text=True).stdout)
    calib = os.path.join(tmp, "calib.toml")
    candump = os.path.join(tmp, "run.candump")
    fixes_csv = os.path.join(tmp, "fixes.csv")
    process, url, _ = start_live(["--candump-file", candump, "--calib", calib, "--out", fixes_csv, "--http", "0"])
    try:
        port = int(url.rsplit(":", 1)[1].strip("/"))
        check(url.startswith("http://127.0.0.1:"), "bound to 127.0.0.1 by default: " + url)
        check(listening_addresses(port) == ["0100007F"], "/proc/net/tcp: 127.0.0.1 only, got %s" %
              listening_addresses(port))

        events = read_events(url)
        check(events[0][0] == "site", "the first event is site")
        fixes = [e for e in events if e[0] == "fix"]
        check(events[-1][0] == "end", "the last event is end")
        # The CSV is committed when the run ends, before the map lingers.
        deadline = time.monotonic() + 10
        while not os.path.exists(fixes_csv) and time.monotonic() < deadline:
            time.sleep(0.05)
        with open(fixes_csv) as f:
            csv_rows = list(csv.DictReader(f))
        check(len(csv_rows) == windows, "CSV has %d windows, recording %d" % (len(csv_rows), windows))
        check(len(fixes) == len(csv_rows), "%d fix events for %d CSV lines" % (len(fixes), len(csv_rows)))
        check(events[-1][2] == {"last_n": len(csv_rows)}, "end: %s" % events[-1][2])
        check([int(e[1]) for e in fixes] == list(range(1, len(fixes) + 1)), "ids 1..N")
        check([e[2]["n"] for e in fixes] == list(range(1, len(fixes) + 1)), "n 1..N")

        # Each event against its CSV line, by column name.
        numeric = ["window", "t_s", "emitters_used", "residual_um"]
        pose = ["x_mm", "y_mm", "z_mm", "yaw_deg", "sigma_x_mm", "sigma_y_mm"]
        header = csv_rows[0].keys() if csv_rows else []
        if "quality" in header:
            numeric.append("quality")
        located = 0
        for (_, _, event), row in zip(fixes, csv_rows):
            where = "window %s" % row["window"]
            check(event["status"] == row["status"], "%s: status %r vs CSV %r" % (where, event["status"], row["status"]))
            for column in numeric:
                check(event[column] == number_or_none(row[column]),
                      "%s: %s %r vs CSV %r" % (where, column, event[column], row[column]))
            if event["ok"]:
                located += 1
                for column in pose:
                    check(event[column] == float(row[column]),
                          "%s: %s %r vs CSV %r" % (where, column, event[column], row[column]))
                e = event["ellipse95"]
                check(e is not None and e["major_mm"] >= e["minor_mm"] > 0, "%s: ellipse %s" % (where, e))
                # The ellipse's major axis from the covariance the event carries.
                xx, xy, yy = event["cov_xx_mm2"], event["cov_xy_mm2"], event["cov_yy_mm2"]
                big = (xx + yy) / 2 + (((xx - yy) / 2) ** 2 + xy * xy) ** 0.5
                check(abs(e["major_mm"] - (5.991464547107979 * big) ** 0.5) < 1e-5 * e["major_mm"],
                      "%s: major axis" % where)
                check(abs(event["sigma_x_mm"] - xx ** 0.5) < 1e-4 + 1e-6 * xx ** 0.5, "%s: sigma_x from cov" % where)
            else:
                check(all(event[c] is None for c in pose) and event["ellipse95"] is None,
                      "%s: no position, pose fields null" % where)
                check(row["status"] != "ok", "%s: CSV status of a window without a position" % where)
        check(0 < located < len(fixes), "some windows located, some not (%d of %d)" % (located, len(fixes)))

        # Rows: as `vlp decode --format jsonl --counters` of the same frames.
        decoded = subprocess.run([VLP, "decode", "--candump", candump, "--format", "jsonl", "--counters"],
                                 capture_output=True, text=True)
        by_window = {}
        for line in decoded.stdout.splitlines():
            r = json.loads(line)
            by_window.setdefault(r["window"], []).append(r)
        for _, _, event in fixes:
            check(event["rows"] == by_window.get(event["window"]),
                  "window %s: rows %s vs decode %s" % (event["window"], event["rows"], by_window.get(event["window"])))
        last = fixes[-1][2]["counts"]
        check(last["windows"] == windows and last["fixes"] + last["no_fix"] == windows, "counts: %s" % last)
        check(last["missing_frames"] == 1, "the recording's one missing frame: %s" % last)
        check(last["overrun_windows"] == 1, "the recording's one overrun window: %s" % last)
        check(last["flagged_rows"] == 1 + 1 + 3, "flagged rows: %s" % last)
        check(fixes[0][2]["counts"]["windows"] == 1, "counts of the first event")

        # The site: calib.toml's emitters.
        with open(calib, "rb") as f:
            toml = tomllib.load(f)
        site = events[0][2]
        want = [(str(e["id"]), e["x_mm"], e["y_mm"], e["z_mm"]) for e in toml["emitter"]]
        got = [(e["id"], e["x_mm"], e["y_mm"], e["z_mm"]) for e in site["emitters"]]
        check(got == want, "site emitters %s vs calib.toml %s" % (got, want))

        # The fields docs/live-map.md lists, against the keys sent.
        tables = doc_tables(DOC)
        def keys(heading, objects):
            check(heading in tables, "docs/live-map.md has a table '### %s'" % heading)
            for o in objects:
                check(list(o.keys()) == tables.get(heading), "%s: keys %s vs docs %s" %
                      (heading, list(o.keys()), tables.get(heading)))
        keys("`site`", [site])
        keys("`site` emitters[]", site["emitters"])
        keys("`fix`", [e[2] for e in fixes])
        keys("`fix` counts", [e[2]["counts"] for e in fixes])
        keys("`fix` ellipse95", [e[2]["ellipse95"] for e in fixes if e[2]["ellipse95"]])
        keys("`end`", [events[-1][2]])

        # Resumed after Last-Event-ID: the rest only, then end.
        resumed = read_events(url, {"Last-Event-ID": "20"})
        ids = [int(e[1]) for e in resumed if e[0] == "fix"]
        check(resumed[0][0] == "site" and ids == list(range(21, len(fixes) + 1)) and resumed[-1][0] == "end",
              "resumed after 20: %s" % ids)
        check([e[2] for e in resumed if e[0] == "fix"] == [e[2] for e in fixes[20:]], "resumed events equal")

        # Read-only, and nothing else.
        status, headers, body = request(url)
        check(status == 200 and headers.get("Content-Type", "").startswith("text/html"), "GET / %s" % status)
        check(b"<svg" in body and b"EventSource" in body, "the page")
        check(not re.search(rb"(src|href)\s*=\s*[\"']?(https?:)?//", body), "the page loads nothing from elsewhere")
        check("connect-src 'self'" in headers.get("Content-Security-Policy", ""), "CSP: %s" %
              headers.get("Content-Security-Policy"))
        status, headers, body = request(url, "HEAD")
        check(status == 200 and body == b"", "HEAD / %s %r" % (status, body[:40]))
        status, headers, body = request(url + "events", "HEAD")
        check(status == 200 and body == b"", "HEAD /events %s" % status)
        for method, path in [("POST", ""), ("POST", "events"), ("PUT", "events"), ("DELETE", ""), ("PATCH", "x")]:
            status, headers, body = request(url + path, method)
            check(status == 405 and headers.get("Allow") == "GET, HEAD", "%s /%s: %s %s" % (method, path, status,
                                                                                            headers.get("Allow")))
        for path in ["nope", "events/x", "fixes.csv", "..%2f..%2fetc/passwd"]:
            status, _, _ = request(url + path)
            check(status == 404, "GET /%s: %s" % (path, status))
        status, _, _ = request(url, headers={"Host": "evil.example:%d" % port})
        check(status == 403, "a foreign Host header: %s" % status)
        status, _, _ = request(url.replace("127.0.0.1", "localhost"))
        check(status == 200, "Host localhost: %s" % status)
    finally:
        process.terminate()  # SIGTERM ends the linger
        _, err = process.communicate(timeout=30)
    check(process.returncode == 0, "vlp live exit %s: %s" % (process.returncode, err))
    check("fix events" in err, "the map's summary line: " + err)

    # --http-linger-s 0 (the default): when the input ends, a page still
    # connected gets the rest and `end`, then vlp exits by itself.
    fifo = os.path.join(tmp, "run.fifo")
    os.mkfifo(fifo)
    with open(candump) as f:
        log = f.readlines()
    process = subprocess.Popen([VLP, "live", "--candump-file", fifo, "--calib", calib, "--out", os.devnull,
                                "--http", "0"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    with open(fifo, "w") as feed:
        feed.writelines(log[:10])  # vlp reads the first bytes before it serves
        feed.flush()
        url = None
        while url is None:
            line = process.stderr.readline()
            check(line != "", "vlp live printed its map URL")
            if not line:
                break
            m = re.match(r"vlp live: map: (http://\S+/)$", line.strip())
            url = m.group(1) if m else None
        result = {}
        reader = threading.Thread(target=lambda: result.update(events=read_events(url)))
        reader.start()
        time.sleep(0.5)  # connected while the input is still open
        feed.writelines(log[10:])
    reader.join(30)
    try:
        process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        process.kill()
    got = result.get("events", [])
    check(process.returncode == 0, "linger 0: exit %s" % process.returncode)
    check(got and got[-1][0] == "end" and len([e for e in got if e[0] == "fix"]) == windows,
          "linger 0: the connected client got all %d fixes and end (%d events)" % (windows, len(got)))

    # --http-bind names the address; 127.0.0.1:0 as --http too.
    for args in (["--http", "0", "--http-bind", "127.0.0.1"], ["--http", "127.0.0.1:0"]):
        process, url, _ = start_live(["--candump-file", candump, "--calib", calib, "--out", os.devnull] + args, 5)
        try:
            port = int(url.rsplit(":", 1)[1].strip("/"))
            check(listening_addresses(port) == ["0100007F"], "%s: listening on %s" % (args, listening_addresses(port)))
        finally:
            process.terminate()
            process.communicate(timeout=30)

    # Told otherwise: every interface (and no loopback Host check).
    process, url, _ = start_live(["--candump-file", candump, "--calib", calib, "--out", os.devnull, "--http", "0",
                                  "--http-bind", "0.0.0.0"], 5)
    try:
        port = int(url.rsplit(":", 1)[1].strip("/"))
        check(url.startswith("http://0.0.0.0:"), "--http-bind 0.0.0.0: " + url)
        check(listening_addresses(port) == ["00000000"], "0.0.0.0: listening on %s" % listening_addresses(port))
        status, _, _ = request("http://127.0.0.1:%d/" % port, headers={"Host": "robot.example:%d" % port})
        check(status == 200, "0.0.0.0: a named Host: %s" % status)
    finally:
        process.terminate()
        process.communicate(timeout=30)

    # Bad flags: one line, exit status 2.
    for args, message in [(["--http", "abc"], "vlp: error: --http: 'abc': expected [ADDR:]PORT"),
                          (["--http", "70000"], "vlp: error: --http: '70000': expected [ADDR:]PORT"),
                          (["--http", "::1:80"], "vlp: error: --http: '::1:80': write an IPv6 address in brackets"),
                          (["--http-bind", "127.0.0.1"], "vlp: error: --http-bind: needs --http"),
                          (["--http", "0", "--http-bind", "10.1.2.3"], "vlp: error: --http: cannot listen on 10.1.2.3:0"),
                          (["--http", "127.0.0.1:0", "--http-bind", "0.0.0.0"],
                           "vlp: error: --http-bind: 0.0.0.0 and --http 127.0.0.1:0 name two addresses")]:
        r = subprocess.run([VLP, "live", "--candump-file", candump, "--calib", calib, "--out", os.devnull] + args,
                           capture_output=True, text=True, timeout=30)
        check(r.returncode == 2 and r.stderr.startswith(message) and r.stderr.count("\n") == 1,
              "%s: exit %s, %r" % (args, r.returncode, r.stderr))

if failures:
    print("%d checks failed" % len(failures), file=sys.stderr)
    sys.exit(1)
print("map_http: all checks passed")
