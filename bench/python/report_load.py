"""How long a report takes to open in headless Chromium: the navigation timing of five loads.

    python3 bench/python/report_load.py R/report.html

Needs Debian's chromium and chromium-driver. Prints DOMContentLoaded and load, ms after the
navigation started, for each load (the first without a warm cache).
"""

import json
import pathlib
import subprocess
import sys
import tempfile
import time
import urllib.request

PORT = 9533


def call(method, path, body=None):
    data = json.dumps(body).encode() if body is not None else None
    request = urllib.request.Request(f"http://127.0.0.1:{PORT}{path}", method=method, data=data,
                                     headers={"Content-Type": "application/json"})
    return json.loads(urllib.request.urlopen(request).read())


def main(page):
    url = pathlib.Path(page).resolve().as_uri()
    driver = subprocess.Popen(["chromedriver", f"--port={PORT}"], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    try:
        time.sleep(1.5)
        profile = tempfile.mkdtemp(prefix="decomp-chromium-")
        options = {"binary": "/usr/bin/chromium", "args": [
            "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
            "--disable-component-update", "--no-first-run", f"--user-data-dir={profile}",
            "--window-size=1280,800"]}
        caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome", "goog:chromeOptions": options}}}
        session = call("POST", "/session", caps)["value"]["sessionId"]
        timing = ("const n = performance.getEntriesByType('navigation')[0];"
                  "return [n.domContentLoadedEventEnd, n.loadEventEnd];")
        for k in range(5):
            call("POST", f"/session/{session}/url", {"url": url})
            loaded, done = call("POST", f"/session/{session}/execute/sync",
                                {"script": timing, "args": []})["value"]
            print(f"load {k + 1}: DOMContentLoaded {loaded:.0f} ms, load {done:.0f} ms")
        call("DELETE", f"/session/{session}")
    finally:
        driver.kill()


if __name__ == "__main__":
    main(sys.argv[1])
