#!/usr/bin/env python3
"""How long `gltape view` takes to show a call of a 1 M-call trace.

usage: bench/viewer/seek.py GLTAPE VIEW_MAKE_TRACE [WORK_DIR [VIEW_OPTION...]]

Writes a trace of 4 frames x 31 250 small triangles (8 calls each: 1 000 024
calls), starts `gltape view` on it (soft), and measures: the first pass
(until the page's status says ready: the call index, then the thumbnails'
replay), then /api/view (buffers and GL state after a call) for calls in
this order: the last call (a seek forward over the whole trace), call 10
(a seek backwards), a call half way, the same call again (cached), the call
after it (one call forward), five random calls, and then the worst case of
save points: the call before each of the 20 save points after call 100 000,
from the last down (each a seek backwards: a restore, then a whole interval
replayed). VIEW_OPTIONs go to
`gltape view` (`--snapshot-mb 0`: no save points, every seek backwards
replays from the start of the trace). Prints the save points' count and
memory (/api/status).
"""
import http.client
import json
import os
import random
import re
import subprocess
import sys
import tempfile
import time


def main():
    gltape, make_trace = sys.argv[1], sys.argv[2]
    work = sys.argv[3] if len(sys.argv) > 3 else tempfile.mkdtemp(prefix="view-seek-")
    trace = os.path.join(work, "million.gltape")
    if not os.path.exists(trace):
        subprocess.run([make_trace, trace, "seek-benchmark", "4", "31250"], check=True)
    t0 = time.time()
    proc = subprocess.Popen([gltape, "view", trace] + sys.argv[4:], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        m = re.search(r":(\d+)/\?token=(\w+)", proc.stdout.readline())
        port, token = int(m.group(1)), m.group(2)

        def get(path):
            c = http.client.HTTPConnection("127.0.0.1", port, timeout=300)
            c.request("GET", path + ("&" if "?" in path else "?") + "token=" + token)
            r = c.getresponse()
            body = r.read()
            assert r.status == 200, (path, r.status, body[:200])
            return body

        calls_ready = None
        while True:
            s = json.loads(get("/api/status"))
            if s["ready"] and calls_ready is None:
                calls_ready = time.time() - t0
            if s["phase"] == "ready":
                break
            time.sleep(0.02)
        first_pass = time.time() - t0
        calls = s["calls"]
        print("trace: %d calls, %d frames" % (calls, s["frames"]))
        print("first pass: %.2f s (call index %.2f s, then the thumbnails' replay)" % (first_pass, calls_ready))
        rng = random.Random(1)
        order = [("last call (forward over the whole trace)", calls - 1), ("call 10 (backwards)", 10),
                 ("half way", calls // 2), ("half way again (cached)", calls // 2),
                 ("the next call", calls // 2 + 1)]
        order += [("random", rng.randrange(calls)) for _ in range(5)]
        interval = s.get("save_interval") or 4096
        first = (100000 // interval + 1) * interval - 1
        order += [("backwards, before a save point", first + k * interval - 1) for k in range(20, 0, -1)]
        order += [("random, after the walk", rng.randrange(calls)) for _ in range(5)]
        worst = 0
        for what, call in order:
            t = time.time()
            get("/api/view?call=%d" % call)
            get("/api/buffer?call=%d&kind=color" % call)
            dt = time.time() - t
            worst = max(worst, dt)
            print("  call %7d %-42s %.3f s" % (call, what, dt))
        print("worst: %.3f s" % worst)
        s = json.loads(get("/api/status"))
        print("save points: %d, %.1f MiB, every %d calls" %
              (s.get("save_points", 0), s.get("save_point_bytes", 0) / 1048576.0, s.get("save_interval", 0)))
    finally:
        proc.terminate()
        proc.wait()


if __name__ == "__main__":
    main()
