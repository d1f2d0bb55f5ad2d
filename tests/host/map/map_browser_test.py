#!/usr/bin/env python3
"""The live map in a real browser: Debian's chromium, headless, driven
through the DevTools protocol (tests/support/chromium_cdp.py), loads the
page of `vlp live --candump-file FIFO --http 0` while a recorded run streams
into the FIFO. Checked through the DOM: mid-run (the feed paused) the page
shows some fixes and not all; after the run it shows all N, the end of the
run, the last fix's x/y equal to the fixes CSV's (by column name), one track
point per located window, the site's emitters, the last window's rows and
the counters; no script error or blocked load (CSP) on the way. A
screenshot is taken and must be more than 10 kB.

usage: map_browser_test.py VLP MAP_RECORDING OUT_DIR [SCREENSHOT_COPY]
"""

import csv
import os
import re
import shutil
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from chromium_cdp import Chromium  # noqa: E402

VLP, RECORDING, OUT = sys.argv[1:4]
COPY = sys.argv[4] if len(sys.argv) > 4 else None
WINDOWS = 60
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what, file=sys.stderr)


shutil.rmtree(OUT, ignore_errors=True)
os.makedirs(OUT)
windows = int(subprocess.run([RECORDING, OUT, str(WINDOWS)], check=True, capture_output=True, text=True).stdout)
calib = os.path.join(OUT, "calib.toml")
fixes_csv = os.path.join(OUT, "fixes.csv")
with open(os.path.join(OUT, "run.candump")) as f:
    lines = f.readlines()
fifo = os.path.join(OUT, "run.fifo")
os.mkfifo(fifo)

live = subprocess.Popen([VLP, "live", "--candump-file", fifo, "--calib", calib, "--out", fixes_csv, "--http", "0",
                         "--http-linger-s", "120", "--level"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
feed = open(fifo, "w")  # vlp opens it for reading: both opens return

# The first half paced (as a link would bring it), then a pause until the
# page has been looked at, then the rest. vlp reads the log's first bytes
# before it serves the map, so the feed starts now.
half = len(lines) // 2
resume = threading.Event()


def feeder():
    for i, line in enumerate(lines):
        if i == half:
            resume.wait(120)
        feed.write(line)
        feed.flush()
        time.sleep(0.01)
    feed.close()


writer = threading.Thread(target=feeder, daemon=True)
writer.start()
url = None
stderr_lines = []
deadline = time.monotonic() + 60
while time.monotonic() < deadline and url is None:
    line = live.stderr.readline()
    if not line:
        break
    stderr_lines.append(line)
    m = re.match(r"vlp live: map: (http://\S+/)$", line.strip())
    url = m.group(1) if m else None
if url is None:
    live.kill()
    sys.exit("vlp live printed no map URL: " + "".join(stderr_lines))
# The rest of stderr is drained so that vlp never blocks on it.
drain = threading.Thread(target=lambda: stderr_lines.extend(live.stderr), daemon=True)
drain.start()

try:
    with Chromium(width=1200, height=880, timeout_s=60) as browser:
        browser.navigate(url)
        browser.wait_for("Number(document.body.dataset.fixes) >= 5", timeout_s=60)
        time.sleep(0.5)  # the first half has arrived by now
        mid = browser.evaluate("Number(document.body.dataset.fixes)")
        state = browser.evaluate("document.getElementById('state').textContent")
        check(0 < mid < windows, "mid-run the page shows %d of %d fixes" % (mid, windows))
        check(state.startswith("live"), "mid-run state %r" % state)
        check(browser.evaluate("document.body.dataset.ended") == "0", "mid-run: not ended")
        check(browser.evaluate("document.querySelectorAll('#emitters circle.emitter').length") == 3,
              "the site's 3 emitters drawn")
        resume.set()

        browser.wait_for("document.body.dataset.ended === '1'", timeout_s=120)
        shown = browser.evaluate("Number(document.body.dataset.fixes)")
        end_n = browser.evaluate("Number(document.body.dataset.endN)")
        last = browser.evaluate("[document.body.dataset.lastN, document.body.dataset.lastX, "
                                "document.body.dataset.lastY, document.body.dataset.lastStatus]")
        track_points = browser.evaluate(
            "document.getElementById('track').getAttribute('points').trim().split(/\\s+/).filter(Boolean).length")
        row_ids = browser.evaluate(
            "Array.from(document.querySelectorAll('#rows tbody tr')).map(tr => tr.dataset.emitter)")
        missing = browser.evaluate("(document.getElementById('count-missing_frames') || {}).textContent")
        state = browser.evaluate("document.getElementById('state').textContent")
        receiver = browser.evaluate("document.getElementById('receiver').getAttribute('visibility')")
        ellipse_rx = browser.evaluate("Number(document.getElementById('inset-ellipse').getAttribute('rx'))")
        shot = os.path.join(OUT, "live-map.png")
        size = browser.screenshot(shot)
        errors = browser.console_errors()
    writer.join(10)
    with open(fixes_csv) as f:
        rows = list(csv.DictReader(f))
    located = [r for r in rows if r["status"] == "ok" or r["status"].startswith("excluded:")]
    check(len(rows) == windows, "CSV: %d windows of %d" % (len(rows), windows))
    check(shown == len(rows) and end_n == len(rows), "after the run the page shows %s fixes, end %s, CSV %d" %
          (shown, end_n, len(rows)))
    check(int(last[0]) == len(rows), "last event number %s" % last[0])
    check(float(last[1]) == float(rows[-1]["x_mm"]) and float(last[2]) == float(rows[-1]["y_mm"]),
          "last fix x/y %s, %s vs CSV %s, %s" % (last[1], last[2], rows[-1]["x_mm"], rows[-1]["y_mm"]))
    check(last[3] == rows[-1]["status"], "last status %r vs CSV %r" % (last[3], rows[-1]["status"]))
    check(track_points == len(located), "track: %d points, %d located windows" % (track_points, len(located)))
    check(row_ids == ["2", "4", "5"], "the last window's emitter rows %s" % row_ids)
    check(missing == "1", "counter missing frames %r" % missing)
    check(state.startswith("run ended"), "state %r" % state)
    check(receiver == "visible" and ellipse_rx > 0, "receiver and its ellipse drawn (%s, %s)" % (receiver, ellipse_rx))
    check(size > 10000, "screenshot %d bytes" % size)
    check(not errors, "page errors: %s" % errors)
    if COPY:
        shutil.copy(shot, COPY)
finally:
    resume.set()
    live.terminate()
    live.wait(30)
drain.join(5)
check(live.returncode == 0, "vlp live exit %s: %s" % (live.returncode, "".join(stderr_lines)))

if failures:
    print("%d checks failed" % len(failures), file=sys.stderr)
    sys.exit(1)
print("map_browser: all checks passed (screenshot %d bytes)" % size)
