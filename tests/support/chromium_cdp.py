"""A small driver of headless Chromium through the DevTools protocol, for
tests that load a page in a real browser (Python standard library only).

Chromium is started with --remote-debugging-pipe: it reads protocol
commands (JSON, each ended by a NUL byte) from its fd 3 and writes replies
and events to its fd 4. One page target is attached in flat mode; commands
to it carry its sessionId.

    with Chromium() as browser:
        browser.navigate("http://127.0.0.1:8080/")
        browser.wait_for("document.body.dataset.ended === '1'", timeout_s=30)
        print(browser.evaluate("document.title"))
        browser.screenshot("page.png")
"""

import base64
import fcntl
import json
import os
import select
import shutil
import subprocess
import tempfile
import time

CHROMIUM = "/usr/bin/chromium"


class CdpError(RuntimeError):
    pass


class Chromium:
    def __init__(self, executable=CHROMIUM, width=1280, height=800, timeout_s=30.0):
        self.timeout_s = timeout_s
        self._profile = tempfile.mkdtemp(prefix="vlp-chromium-")
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()
        # The child's ends moved to fds >= 10 (not inherited), so that moving
        # them onto 3 and 4 in the child cannot overwrite one with the other.
        high_r = fcntl.fcntl(to_chrome_r, fcntl.F_DUPFD_CLOEXEC, 10)
        high_w = fcntl.fcntl(from_chrome_w, fcntl.F_DUPFD_CLOEXEC, 10)
        os.close(to_chrome_r)
        os.close(from_chrome_w)

        def child_fds():  # in the child, before exec: fds 3 and 4, inherited
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        args = [executable, "--headless=new", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
                "--user-data-dir=" + self._profile, "--no-first-run", "--no-default-browser-check",
                "--disable-extensions", "--disable-background-networking", "--disable-sync",
                "--disable-component-update", "--metrics-recording-only", "--mute-audio",
                "--hide-scrollbars", "--window-size=%d,%d" % (width, height), "about:blank"]
        self._log = tempfile.TemporaryFile()
        # close_fds=False: every other fd of this process is close-on-exec (PEP 446).
        self.process = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=self._log, stderr=self._log,
                                        close_fds=False, preexec_fn=child_fds)
        os.close(high_r)
        os.close(high_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []  # (method, params) of every event, in order
        self._session = None
        self.width, self.height = width, height
        target = self._page_target()
        self._session = self.command("Target.attachToTarget", {"targetId": target, "flatten": True},
                                     session=False)["sessionId"]
        self.command("Page.enable")
        self.command("Runtime.enable")
        self.command("Log.enable")  # CSP violations, failed loads
        self.command("Emulation.setDeviceMetricsOverride",
                     {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})

    # -- the protocol
    def _send(self, message):
        data = json.dumps(message).encode() + b"\0"
        while data:
            n = os.write(self._to_chrome, data)
            data = data[n:]

    def _receive(self, deadline):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise CdpError("no reply from chromium in time")
            ready, _, _ = select.select([self._from_chrome], [], [], left)
            if not ready:
                continue
            chunk = os.read(self._from_chrome, 1 << 20)
            if not chunk:
                raise CdpError("chromium closed its pipe (exit status %s): %s" % (self.process.poll(), self.log()))
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def command(self, method, params=None, session=True, timeout_s=None):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session and self._session:
            message["sessionId"] = self._session
        self._send(message)
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            reply = self._receive(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise CdpError("%s: %s" % (method, reply["error"]))
                return reply.get("result", {})
            if "method" in reply:
                self.events.append((reply["method"], reply.get("params", {})))

    def _page_target(self):
        deadline = time.monotonic() + self.timeout_s
        while time.monotonic() < deadline:
            targets = self.command("Target.getTargets", session=False)["targetInfos"]
            pages = [t["targetId"] for t in targets if t["type"] == "page"]
            if pages:
                return pages[0]
            time.sleep(0.05)
        raise CdpError("chromium has no page target")

    # -- what a test does
    def navigate(self, url):
        """Loads url and waits for its load event."""
        self.events.clear()
        result = self.command("Page.navigate", {"url": url})
        if result.get("errorText"):
            raise CdpError("navigate %s: %s" % (url, result["errorText"]))
        self.wait_event("Page.loadEventFired")

    def wait_event(self, method, timeout_s=None):
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            for m, params in self.events:
                if m == method:
                    return params
            self.evaluate("0", timeout_s=max(0.1, deadline - time.monotonic()))  # pumps events
            if time.monotonic() > deadline:
                raise CdpError("no %s in time" % method)
            time.sleep(0.02)

    def evaluate(self, expression, timeout_s=None):
        """The value of a JavaScript expression in the page (JSON-able)."""
        result = self.command("Runtime.evaluate", {"expression": expression, "returnByValue": True},
                              timeout_s=timeout_s)
        if "exceptionDetails" in result:
            raise CdpError("%s: %s" % (expression, result["exceptionDetails"].get("text")))
        return result["result"].get("value")

    def wait_for(self, expression, timeout_s=None, poll_s=0.05):
        """Polls expression until it is truthy; returns its value."""
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        while True:
            value = self.evaluate(expression)
            if value:
                return value
            if time.monotonic() > deadline:
                raise CdpError("not true in time: %s (last value %r)" % (expression, value))
            time.sleep(poll_s)

    def screenshot(self, path):
        """A PNG of the viewport; returns its size in bytes."""
        data = base64.b64decode(self.command("Page.captureScreenshot", {"format": "png"})["data"])
        with open(path, "wb") as f:
            f.write(data)
        return len(data)

    def console_errors(self):
        """Exceptions and console errors the page raised so far."""
        out = []
        for method, params in self.events:
            if method == "Runtime.exceptionThrown":
                out.append(params["exceptionDetails"].get("text", "") + " " +
                           str(params["exceptionDetails"].get("exception", {}).get("description", "")))
            elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
                out.append(params["entry"].get("text", ""))
            elif method == "Runtime.consoleAPICalled" and params.get("type") == "error":
                out.append(" ".join(str(a.get("value", a.get("description", ""))) for a in params["args"]))
        return out

    def log(self):
        self._log.seek(0)
        return self._log.read().decode(errors="replace")[-2000:]

    def close(self):
        if self.process.poll() is None:
            try:
                self._send({"id": self._next_id + 1, "method": "Browser.close", "params": {}})
                self.process.wait(timeout=10)
            except (OSError, subprocess.TimeoutExpired):
                self.process.kill()
                self.process.wait()
        for fd in (self._to_chrome, self._from_chrome):
            try:
                os.close(fd)
            except OSError:
                pass
        shutil.rmtree(self._profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
