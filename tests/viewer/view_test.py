#!/usr/bin/env python3
"""End-to-end tests of `gltape view`, driving the page in headless Chromium
through the DevTools protocol (a small stdlib websocket client, below).

usage: view_test.py CASE --gltape PATH --traces DIR --make-trace PATH --work DIR [--screenshot PNG]

CASE: opens, call_pixels, state, side_by_side, escaping, token, out_of_range,
screenshot. Exit status 77 (skipped) when chromium (or, for side_by_side,
the osmesa backend) is missing.
"""
import argparse
import base64
import http.client
import json
import os
import re
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.parse
import zlib

SKIP = 77


class Failure(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failure(what)


# ---------------------------------------------------------------- the viewer

class Viewer:
    def __init__(self, gltape, trace, *extra):
        self.proc = subprocess.Popen([gltape, "view", trace, *extra], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        m = re.match(r"gltape view: (http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]+))", line)
        if not m:
            self.close()
            raise Failure("no URL printed: %r %s" % (line, self.proc.stderr.read()))
        self.url, self.port, self.token = m.group(1), int(m.group(2)), m.group(3)

    def get(self, path, token=True):
        """(status, headers, body bytes) of GET path (the token appended unless token=False)."""
        if token:
            path += ("&" if "?" in path else "?") + "token=" + (self.token if token is True else token)
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
        c.request("GET", path)
        r = c.getresponse()
        body = r.read()
        c.close()
        return r.status, dict(r.getheaders()), body

    def json(self, path):
        status, _, body = self.get(path)
        check(status == 200, "%s: %d %s" % (path, status, body[:200]))
        return json.loads(body)

    def wait_ready(self, timeout=120):
        end = time.time() + timeout
        while time.time() < end:
            s = self.json("/api/status")
            if s["phase"] == "ready":
                return s
            check(s["phase"] != "failed", "indexing failed: %s" % s.get("error"))
            time.sleep(0.1)
        raise Failure("the viewer did not finish indexing in %d s" % timeout)

    def close(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()


# ------------------------------------------------ DevTools protocol client

class WebSocket:
    """Just enough of RFC 6455 for the DevTools protocol: text frames, client masking."""

    def __init__(self, url):
        u = urllib.parse.urlparse(url)
        self.sock = socket.create_connection((u.hostname, u.port), timeout=60)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall(("GET %s HTTP/1.1\r\nHost: %s:%d\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                           "Sec-WebSocket-Key: %s\r\nSec-WebSocket-Version: 13\r\n\r\n"
                           % (u.path, u.hostname, u.port, key)).encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            check(chunk, "websocket handshake: connection closed")
            head += chunk
        check(head.split(b"\r\n")[0].split()[1] == b"101", "websocket handshake: %r" % head[:100])
        self.buf = head.split(b"\r\n\r\n", 1)[1]

    def send(self, text):
        data = text.encode()
        n = len(data)
        header = bytes([0x81])
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 65536:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        self.sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def _read(self, n):
        while len(self.buf) < n:
            chunk = self.sock.recv(1 << 20)
            check(chunk, "websocket closed")
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def recv(self):
        message = b""
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            payload = self._read(n)
            opcode = b0 & 0x0F
            if opcode in (0, 1, 2):
                message += payload
                if b0 & 0x80:
                    return message.decode()
            elif opcode == 8:
                raise Failure("websocket closed by the browser")


class Browser:
    def __init__(self, work):
        exe = shutil.which("chromium") or shutil.which("chromium-browser")
        if not exe:
            print("chromium is not installed (apt-get install chromium): skipped")
            sys.exit(SKIP)
        self.profile = tempfile.mkdtemp(prefix="chromium-", dir=work)
        self.log = open(os.path.join(work, "chromium.log"), "w")
        self.proc = subprocess.Popen([exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                                      "--remote-debugging-port=0", "--user-data-dir=" + self.profile,
                                      "--window-size=1500,950", "about:blank"],
                                     stdout=self.log, stderr=self.log)
        port_file = os.path.join(self.profile, "DevToolsActivePort")
        end = time.time() + 60
        while not (os.path.exists(port_file) and open(port_file).read().strip()):
            check(time.time() < end and self.proc.poll() is None, "chromium did not start (see chromium.log)")
            time.sleep(0.1)
        port = int(open(port_file).read().split()[0])
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
        c.request("GET", "/json/list")
        pages = [t for t in json.loads(c.getresponse().read()) if t["type"] == "page"]
        check(pages, "chromium has no page")
        self.ws = WebSocket(pages[0]["webSocketDebuggerUrl"])
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            m = json.loads(self.ws.recv())
            if m.get("id") == self.next_id:
                check("error" not in m, "%s: %s" % (method, m.get("error")))
                return m["result"]

    def eval(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, awaitPromise=True, returnByValue=True)
        check("exceptionDetails" not in r, "page: %s: %s" % (expression[:80], r.get("exceptionDetails")))
        return r["result"].get("value")

    def wait(self, expression, what, timeout=60):
        end = time.time() + timeout
        while time.time() < end:
            v = self.eval(expression)
            if v:
                return v
            time.sleep(0.05)
        raise Failure("timed out waiting for %s (%s)" % (what, expression))

    def open(self, url):
        self.call("Page.enable")
        self.call("Page.navigate", url=url)
        # the first pass replays the trace on every side (two backends for a
        # side-by-side view): slow in a sanitizer build on a loaded machine
        self.wait("document.body && document.body.dataset.phase === 'ready' && document.body.dataset.loaded === 'yes'",
                  "the page to be ready", timeout=150)

    def click(self, selector):
        """A real mouse click at the centre of the element (scrolled into view)."""
        box = self.eval("(() => { const e = document.querySelector(%s); if (!e) return null;"
                        " e.scrollIntoView({block: 'center'}); const r = e.getBoundingClientRect();"
                        " return [r.left + r.width / 2, r.top + r.height / 2]; })()" % json.dumps(selector))
        check(box, "nothing matches %s" % selector)
        for kind in ("mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", type=kind, x=box[0], y=box[1], button="left", clickCount=1)

    def show_call(self, call):
        """Brings call's row into the list (the jump box) and clicks it."""
        self.eval("(() => { const j = document.getElementById('jump'); j.value = '%d';"
                  " j.dispatchEvent(new Event('change')); })()" % call)
        self.wait("document.body.dataset.shownCall === '%d'" % call, "call %d shown after the jump" % call)
        self.eval("delete document.body.dataset.shownCall")
        self.click('.call[data-call="%d"]' % call)
        self.wait("document.body.dataset.shownCall === '%d'" % call, "call %d shown after the click" % call)

    def canvas_rgba(self, canvas_id):
        b64 = self.eval("(() => { const c = document.getElementById('%s');"
                        " const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;"
                        " let s = ''; for (let i = 0; i < d.length; i += 8192)"
                        " s += String.fromCharCode.apply(null, d.subarray(i, i + 8192));"
                        " return [c.width, c.height, btoa(s)]; })()" % canvas_id)
        return b64[0], b64[1], base64.b64decode(b64[2])

    def close(self):
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


# ------------------------------------------------------------------ helpers

def read_png(path):
    """(width, height, channels, bytes top-down) of an 8-bit gray or RGBA PNG."""
    data = open(path, "rb").read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % path)
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
            check(depth == 8 and ctype in (0, 6), "%s: unexpected PNG type" % path)
            channels = 4 if ctype == 6 else 1
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * channels
    out = bytearray()
    prev = bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out += line
        prev = line
    return width, height, channels, bytes(out)


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return r.returncode, r.stdout


def trace_info(gltape, trace):
    rc, out = run([gltape, "info", trace])
    check(rc == 0, out)
    fields = dict(line.split(": ", 1) for line in out.splitlines() if ": " in line)
    return fields


def dump_calls(gltape, trace):
    rc, out = run([gltape, "dump", trace])
    check(rc == 0, out[-500:])
    calls = []
    for line in out.splitlines():
        m = re.match(r"(\d+) (\w+)\((.*)\)", line)
        if m:
            calls.append((int(m.group(1)), m.group(2), m.group(3), line))
    return calls


def outside_begin_end(calls):
    """Call numbers that lie outside glBegin/glEnd (where the state can be read)."""
    inside, out = False, set()
    for n, name, _, _ in calls:
        if name == "glBegin":
            inside = True
        if not inside:
            out.add(n)
        if name == "glEnd":
            inside = False
    return out


# -------------------------------------------------------------------- cases

def case_opens(a, browser):
    trace = os.path.join(a.traces, "primitives.gltape")
    info = trace_info(a.gltape, trace)
    v = Viewer(a.gltape, trace)
    try:
        browser.open(v.url)
        check(browser.eval("document.getElementById('program').textContent") == info["program"],
              "program name shown")
        frames = browser.wait("document.querySelectorAll('#frames .thumb').length", "the frame strip")
        check(frames == int(info["frames"]), "frame strip has %s thumbnails, the trace %s frames"
              % (frames, info["frames"]))
        browser.wait("[...document.querySelectorAll('#frames .thumb')].every((c) => c.width > 1)",
                     "every thumbnail drawn")
        calls = dump_calls(a.gltape, trace)
        first_rows = browser.wait(
            "(() => { const r = [...document.querySelectorAll('#calls-rows .call')].map((d) => d.textContent);"
            " return r.length > 5 && !r.some((t) => t.endsWith('…')) ? r : null; })()", "the call list")
        check(first_rows[:5] == [c[3] for c in calls[:5]],
              "call list rows %r, gltape dump %r" % (first_rows[:5], [c[3] for c in calls[:5]]))
        # The filter keeps only the calls of the frame whose name matches.
        browser.eval("(() => { const f = document.getElementById('filter'); f.value = 'glvertex';"
                     " f.dispatchEvent(new Event('input')); })()")
        rows = browser.wait("(() => { const r = [...document.querySelectorAll('#calls-rows .call')]"
                            ".map((d) => d.textContent); return r.length && r.every((t) => / glVertex/.test(t))"
                            " ? r : null; })()", "the filtered list")
        check(len(rows) > 0, "filter")
    finally:
        v.close()


def case_call_pixels(a, browser):
    trace = os.path.join(a.traces, "primitives.gltape")
    calls = dump_calls(a.gltape, trace)
    frames = Viewer(a.gltape, trace)
    try:
        frames.wait_ready()
        spans = frames.json("/api/frames")
        # A drawing call in the middle of frame 1, after which the frame is partly drawn.
        f1 = spans[1]
        ends = [n for n, name, _, _ in calls if f1["first"] <= n < f1["end"] and name == "glEnd"]
        check(ends, "frame 1 has no glEnd")
        call = ends[len(ends) // 2]
        out = os.path.join(a.work, "dump-calls")
        shutil.rmtree(out, ignore_errors=True)
        rc, text = run([a.gltape, "replay", trace, "--backend", "soft", "--dump", out, "--dump-calls", str(call)])
        check(rc == 0, text)
        stem = os.path.join(out, "call-%09d" % call)
        w, h, _, want = read_png(stem + "-color.png")
        browser.open(frames.url)
        browser.show_call(call)
        cw, ch, got = browser.canvas_rgba("color")
        check((cw, ch) == (w, h), "canvas %dx%d, dump %dx%d" % (cw, ch, w, h))
        diff = sum(1 for i in range(0, len(want), 4) if got[i:i + 3] != want[i:i + 3])
        check(diff == 0, "%d pixels of the colour canvas differ from replay --dump-calls %d" % (diff, call))
        # The colour (alpha too) and the stencil the page got, byte for byte.
        status, headers, raw = frames.get("/api/buffer?call=%d&kind=color" % call)
        check(status == 200 and raw == want, "/api/buffer colour differs from replay --dump-calls")
        if os.path.exists(stem + "-stencil.png"):
            _, _, _, stencil = read_png(stem + "-stencil.png")
            status, _, raw = frames.get("/api/buffer?call=%d&kind=stencil" % call)
            check(status == 200 and raw == stencil, "/api/buffer stencil differs from replay --dump-calls")
        # The depth canvas is the depth buffer in false colour: equal depths one colour, and as
        # many colours as depth values (up to the ramp's resolution).
        status, _, raw = frames.get("/api/buffer?call=%d&kind=depth" % call)
        check(status == 200 and len(raw) == w * h * 4, "/api/buffer depth")
        depth = struct.unpack("<%df" % (w * h), raw)
        dw, dh, shown = browser.canvas_rgba("depth")
        check((dw, dh) == (w, h), "depth canvas %dx%d" % (dw, dh))
        colour_of = {}
        for i, z in enumerate(depth):
            c = shown[i * 4:i * 4 + 3]
            check(colour_of.setdefault(z, c) == c, "depth %g shown in two colours" % z)
        check(len(set(colour_of.values())) >= min(len(colour_of), 2), "distinct depths shown alike")
    finally:
        frames.close()


def float_list(text):
    return [float(x) for x in text.split(",")]


def case_state(a, browser):
    trace = os.path.join(a.traces, "lighting.gltape")
    calls = dump_calls(a.gltape, trace)
    readable = outside_begin_end(calls)
    color = next(c for c in calls if c[1] in ("glColor3f", "glColor4f") and c[0] in readable)
    enable = next(c for c in calls if c[1] == "glEnable" and c[0] in readable)
    v = Viewer(a.gltape, trace)
    try:
        browser.open(v.url)
        # glColor: GL_CURRENT_COLOR holds its arguments, marked as changed if they differ from before.
        browser.show_call(color[0])
        row = browser.eval("(() => { const r = document.querySelector('#state tr[data-name=\"GL_CURRENT_COLOR\"]');"
                           " return r && [r.cells[2].textContent, r.classList.contains('changed')]; })()")
        check(row, "no GL_CURRENT_COLOR row")
        want = float_list(color[2]) + ([1.0] if color[1] == "glColor3f" else [])
        got = float_list(row[0])
        check(all(abs(x - y) < 1e-6 for x, y in zip(got, want)) and len(got) == 4,
              "GL_CURRENT_COLOR after %s: %s" % (color[3], row[0]))
        if want != [1.0, 1.0, 1.0, 1.0]:
            check(row[1], "GL_CURRENT_COLOR not marked changed after %s" % color[3])
        # glEnable(CAP): the enables group shows CAP true, marked as changed.
        cap = enable[2].strip()
        browser.show_call(enable[0])
        row = browser.eval("(() => { const r = [...document.querySelectorAll('#state tr')].find((r) =>"
                           " r.dataset.group === 'enables' && r.dataset.name === %s);"
                           " return r && [r.cells[2].textContent, r.classList.contains('changed')]; })()"
                           % json.dumps(cap))
        check(row, "no enables row for %s" % cap)
        check(row[0] == "true" and row[1], "%s after %s: %r" % (cap, enable[3], row))
    finally:
        v.close()


def case_side_by_side(a, browser):
    trace = os.path.join(a.traces, "lines.gltape")
    rc, out = run([a.gltape, "compare", trace, "--a", "soft", "--b", "osmesa", "--bisect"])
    if "not available" in out or "cannot" in out and "osmesa" in out:
        print("osmesa is not available: skipped\n" + out)
        sys.exit(SKIP)
    m = re.search(r"first divergent call: (\d+) ", out)
    check(m, "compare --bisect found no divergent call:\n" + out)
    want = int(m.group(1))
    v = Viewer(a.gltape, trace, "--backend", "soft", "--b", "osmesa")
    try:
        browser.open(v.url)
        text = browser.wait("document.getElementById('divergence').textContent", "the divergence line")
        check(text.startswith("first divergent call: %d " % want), "page says %r, compare --bisect %d" % (text, want))
        browser.click("#divergence")
        browser.wait("document.body.dataset.shownCall === '%d'" % want, "the divergent call shown")
        marked = browser.eval("[...document.querySelectorAll('.call.divergent')].map((d) => +d.dataset.call)")
        check(marked == [want], "rows marked divergent: %r, want [%d]" % (marked, want))
        differing = int(browser.eval("document.getElementById('diff').dataset.differing || '0'"))
        check(differing > 0, "the difference heatmap shows no differing pixel at the divergent call")
        bw, bh, _ = browser.canvas_rgba("color-b")
        check(bw > 0 and bh > 0, "no B colour")
    finally:
        v.close()


EVIL = '<script>window.__gltape_injected = 1</script><img src=x onerror="window.__gltape_injected = 2">&amp;"\''


def make_trace(a, name, program, frames, triangles):
    path = os.path.join(a.work, name)
    rc, out = run([a.make_trace, path, program, str(frames), str(triangles)])
    check(rc == 0, out)
    return path


def case_escaping(a, browser):
    trace = make_trace(a, "evil.gltape", EVIL, 2, 3)
    v = Viewer(a.gltape, trace)
    try:
        browser.open(v.url)
        check(browser.eval("document.getElementById('program').textContent") == EVIL, "program name not shown as text")
        check(browser.eval("typeof window.__gltape_injected") == "undefined", "the trace's markup ran")
        check(browser.eval("document.querySelectorAll('script').length") == 1, "a script element was injected")
        check(browser.eval("document.querySelectorAll('img').length") == 0, "an img element was injected")
        status, _, body = v.get("/api/status")
        check(status == 200 and json.loads(body)["header"][0][1] == EVIL, "status JSON keeps the name")
    finally:
        v.close()


def case_token(a, _browser):
    trace = os.path.join(a.traces, "primitives.gltape")
    v = Viewer(a.gltape, trace)
    try:
        v.wait_ready()
        drawn = v.json("/api/frames")[1]["first"]
        for path in ("/", "/view.js", "/api/status", "/api/view?call=%d" % drawn,
                     "/api/buffer?call=%d&kind=color" % drawn):
            status, _, _ = v.get(path, token=False)
            check(status == 403, "%s without a token: %d" % (path, status))
            status, _, _ = v.get(path, token="0" * len(v.token))
            check(status == 403, "%s with a wrong token: %d" % (path, status))
            status, headers, _ = v.get(path)
            check(status == 200, "%s with the token: %d" % (path, status))
            csp = headers.get("Content-Security-Policy", "")
            check("default-src 'none'" in csp and "connect-src 'self'" in csp, "%s: CSP %r" % (path, csp))
        # No path of the file system is reachable.
        for path in ("/../../../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/etc/passwd", "/index.html/../x"):
            status, _, body = v.get(path)
            check(status == 404 and b"root:" not in body, "%s: %d" % (path, status))
        # Listening on 127.0.0.1 only: another loopback address is refused.
        s = socket.socket()
        s.settimeout(5)
        try:
            refused = s.connect_ex(("127.0.0.2", v.port)) != 0
        finally:
            s.close()
        check(refused, "the server answers on 127.0.0.2")
    finally:
        v.close()


def case_out_of_range(a, _browser):
    trace = os.path.join(a.traces, "primitives.gltape")
    info = trace_info(a.gltape, trace)
    calls, frames = int(info["calls"]), int(info["frames"])
    v = Viewer(a.gltape, trace)
    try:
        v.wait_ready()
        for path, what in (("/api/view?call=%d" % calls, "call %d is out of range" % calls),
                           ("/api/buffer?call=%d&kind=color" % (calls + 5), "call %d is out of range" % (calls + 5)),
                           ("/api/thumb?frame=%d" % frames, "frame %d is out of range" % frames),
                           ("/api/calls?frame=%d&start=0&count=10" % len(v.json("/api/frames")),
                            "frame %d is out of range" % len(v.json("/api/frames")))):
            status, _, body = v.get(path)
            check(status == 404 and what in body.decode(), "%s: %d %r" % (path, status, body[:200]))
        status, _, _ = v.get("/api/view?call=%d" % (calls - 1))
        check(status == 200, "the last call: %d" % status)
        status, _, _ = v.get("/api/view?call=-1")
        check(status == 400, "a negative call: %d" % status)
    finally:
        v.close()


def case_screenshot(a, browser):
    trace = os.path.join(a.traces, "texturing.gltape")
    calls = dump_calls(a.gltape, trace)
    v = Viewer(a.gltape, trace)
    try:
        spans = v.wait_ready() and v.json("/api/frames")
        f = spans[min(1, len(spans) - 1)]
        ends = [n for n, name, _, _ in calls if f["first"] <= n < f["end"] and name == "glEnd"]
        check(ends, "frame 1 has no glEnd")
        call = ends[len(ends) * 2 // 3]
        browser.open(v.url)
        browser.wait("[...document.querySelectorAll('#frames .thumb')].every((c) => c.width > 1)", "thumbnails")
        browser.show_call(call)
        browser.eval("(() => { const z = document.getElementById('zoom'); z.value = '1';"
                     " z.dispatchEvent(new Event('change')); })()")
        shot = base64.b64decode(browser.call("Page.captureScreenshot", format="png")["data"])
        check(len(shot) > 20000, "screenshot of %d bytes" % len(shot))
        os.makedirs(os.path.dirname(a.screenshot), exist_ok=True)
        with open(a.screenshot + ".tmp", "wb") as out:
            out.write(shot)
        os.replace(a.screenshot + ".tmp", a.screenshot)
        check(shot[:8] == b"\x89PNG\r\n\x1a\n", "the screenshot is not a PNG")
    finally:
        v.close()


def case_pixel_history(a, _browser):
    trace = os.path.join(a.traces, "primitives.gltape")
    v = Viewer(a.gltape, trace)
    try:
        v.wait_ready()
        # A pixel that frame 1 draws: the first one (top-down) unlike the top left corner at its end.
        f1 = v.json("/api/frames")[1]
        status, headers, rgba = v.get("/api/buffer?call=%d&kind=color" % (f1["end"] - 1))
        check(status == 200, "frame 1's colour: %d" % status)
        w, h = int(headers["X-Width"]), int(headers["X-Height"])
        i = next(i for i in range(w * h) if rgba[i * 4:i * 4 + 3] != rgba[0:3])
        x, y = i % w, h - 1 - i // w
        rc, want = run([a.gltape, "history", trace, "--frame", "1", "--pixel", "%d,%d" % (x, y)])
        check(rc == 0 and "no call of the frame touched the pixel" not in want, want)
        status, _, body = v.get("/api/history?frame=1&x=%d&y=%d" % (x, y))
        check(status == 200 and body.decode() == want, "/api/history differs from gltape history:\n%s" % body[:500])
        status, _, body = v.get("/api/history?frame=1&x=100000&y=1")
        check(status == 404 and b"outside frame 1" in body, "a pixel outside: %d %r" % (status, body[:200]))
    finally:
        v.close()


def case_pixel_history_click(a, browser):
    """A real click on a pixel of the colour canvas fills the history panel with gltape history's answer."""
    trace = os.path.join(a.traces, "primitives.gltape")
    v = Viewer(a.gltape, trace)
    try:
        v.wait_ready()
        f1 = v.json("/api/frames")[1]
        last = f1["end"] - 1
        status, headers, rgba = v.get("/api/buffer?call=%d&kind=color" % last)
        check(status == 200, "frame 1's colour: %d" % status)
        w, h = int(headers["X-Width"]), int(headers["X-Height"])
        # a pixel frame 1 draws (unlike the top left corner), away from the edges
        i = next(i for i in range(w * h)
                 if rgba[i * 4:i * 4 + 3] != rgba[0:3] and 2 <= i % w < w - 2 and 2 <= i // w < h - 2)
        col, row = i % w, i // w  # row: top-down, as the canvas shows it
        x, y = col, h - 1 - row
        rc, want = run([a.gltape, "history", trace, "--frame", "1", "--pixel", "%d,%d" % (x, y)])
        check(rc == 0 and "no call of the frame touched the pixel" not in want, want)
        browser.open(v.url)
        browser.show_call(last)
        # zoom 4: the pixel's centre is 2 CSS pixels inside it, whatever the event's rounding
        browser.eval("(() => { const z = document.getElementById('zoom'); z.value = '4';"
                     " z.dispatchEvent(new Event('change')); })()")
        browser.wait("document.getElementById('color').width === %d" % w, "the colour canvas")

        def pixel_centre():
            """The pixel's centre on the screen, scrolled into its box's view."""
            pos = browser.eval(
                "(() => { const c = document.getElementById('color'), s = c.parentElement;"
                " const z = c.clientWidth / c.width; c.scrollIntoView({block: 'center'});"
                " s.scrollLeft = Math.max(0, (%d - 10) * z); s.scrollTop = Math.max(0, (%d - 10) * z);"
                " const r = c.getBoundingClientRect(), b = s.getBoundingClientRect();"
                " const px = r.left + c.clientLeft + (%d + 0.5) * z, py = r.top + c.clientTop + (%d + 0.5) * z;"
                " return [px, py, px > b.left && px < b.right && py > b.top && py < b.bottom]; })()"
                % (col, row, col, row))
            check(pos[2], "pixel %d,%d is not visible in the colour canvas' box" % (x, y))
            return pos

        # Hovering shows the pixel's coordinates (and may change the layout: moved again after it).
        for _ in range(2):
            pos = pixel_centre()
            browser.call("Input.dispatchMouseEvent", type="mouseMoved", x=pos[0], y=pos[1])
            shown = browser.wait("document.getElementById('pixel').textContent", "the pixel readout")
        check(shown.startswith("x %d y %d (GL)" % (x, y)),
              "the readout under the cursor at %r: %r, want pixel %d,%d" % (pos, shown, x, y))
        check(not browser.eval("document.getElementById('history-box').open"), "the history panel open before")
        for kind in ("mousePressed", "mouseReleased"):
            browser.call("Input.dispatchMouseEvent", type=kind, x=pos[0], y=pos[1], button="left", clickCount=1)
        text = browser.wait(
            "(() => { const t = document.getElementById('history').textContent;"
            " return document.getElementById('history-box').open && t && !t.endsWith('\\u2026') ? t : null; })()",
            "the history panel", timeout=120)
        check(text == want, "the history panel differs from gltape history:\n%s\n--- want:\n%s" % (text[:800], want[:800]))
    finally:
        v.close()


CASES = {"opens": case_opens, "call_pixels": case_call_pixels, "state": case_state,
         "side_by_side": case_side_by_side, "escaping": case_escaping, "token": case_token,
         "out_of_range": case_out_of_range, "screenshot": case_screenshot, "pixel_history": case_pixel_history,
         "pixel_history_click": case_pixel_history_click}
NEEDS_BROWSER = {"opens", "call_pixels", "state", "side_by_side", "escaping", "screenshot", "pixel_history_click"}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("case", choices=sorted(CASES))
    p.add_argument("--gltape", required=True)
    p.add_argument("--traces", required=True)
    p.add_argument("--make-trace", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--screenshot")
    a = p.parse_args()
    a.work = os.path.join(a.work, a.case)
    os.makedirs(a.work, exist_ok=True)
    browser = Browser(a.work) if a.case in NEEDS_BROWSER else None
    try:
        CASES[a.case](a, browser)
    except Failure as e:
        print("FAIL: %s" % e)
        return 1
    finally:
        if browser:
            browser.close()
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
