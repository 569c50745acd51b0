"""The browser test of `make docs` (make test-docs): the landing page in a real headless
browser (Debian's chromium, driven through Debian's chromedriver by Selenium), served over
HTTP from 127.0.0.1 like any static site.

    python tools/docs/check_site.py build/docs [--depth 1] [--max-pages 150]

Loads index.html, then every local page it links, down to --depth links from the landing page
(1: the landing page and the pages it links directly; a link found on the last level is
requested but not opened). On every page opened: every local link (<a href>) must answer
200, every image must have loaded (complete, natural width > 0), and the browser's console
must hold no error (a resource that failed to load is one). Prints the browser's name and
version, the pages opened and the links checked; exits 1 on any failure.
"""

from __future__ import annotations

import argparse
import subprocess
import functools
import http.server
import sys
import threading
import time
import urllib.error
import urllib.parse
import urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

CHROMEDRIVER = "/usr/bin/chromedriver"
CHROMIUM = "/usr/bin/chromium"


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


class Server(http.server.ThreadingHTTPServer):
    def handle_error(self, request, client_address):
        # The browser closing a connection it no longer needs is not a failure of the site.
        if not isinstance(sys.exc_info()[1], (BrokenPipeError, ConnectionResetError)):
            super().handle_error(request, client_address)


def serve(root):
    handler = functools.partial(Quiet, directory=root)
    server = Server(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, f"http://127.0.0.1:{server.server_address[1]}/"


def status(url, cache):
    if url not in cache:
        try:
            with urllib.request.urlopen(url, timeout=10) as r:
                cache[url] = r.status
        except urllib.error.HTTPError as e:
            cache[url] = e.code
    return cache[url]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("root")
    ap.add_argument("--depth", type=int, default=1)
    ap.add_argument("--max-pages", type=int, default=150)
    args = ap.parse_args()
    server, base = serve(args.root)
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for a in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=1280,900"]:
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    t0 = time.time()
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    failures, cache, opened, checked = [], {}, [], set()
    try:
        caps = driver.capabilities
        version = subprocess.run([CHROMIUM, "--version"], capture_output=True, text=True).stdout
        print(f"check_site: {version.strip()} ({CHROMIUM})")
        print(f"check_site: browser {caps.get('browserName')} {caps.get('browserVersion')} "
              f"(chromedriver {caps.get('chrome', {}).get('chromedriverVersion', '?').split()[0]})")
        queue, seen = [(base + "index.html", 0)], {base + "index.html"}
        while queue and len(opened) < args.max_pages:
            url, depth = queue.pop(0)
            driver.get(url)
            opened.append(url)
            page = url[len(base):]
            for entry in driver.get_log("browser"):
                msg = entry.get("message", "")
                if entry.get("level") == "SEVERE" and "/favicon.ico" not in msg:
                    failures.append(f"{page}: console error: {msg}")
            bad_images = driver.execute_script(
                "return Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
                ".map(i => i.currentSrc || i.src);")
            failures += [f"{page}: image did not load: {src}" for src in bad_images]
            hrefs = driver.execute_script(
                "return Array.from(document.querySelectorAll('a[href]')).map(a => a.href);")
            for href in hrefs:
                target = urllib.parse.urldefrag(href)[0]
                if not target.startswith(base):
                    continue
                checked.add(target)
                code = status(target, cache)
                if code != 200:
                    failures.append(f"{page}: broken link {href} (HTTP {code})")
                    continue
                if (depth + 1 <= args.depth and target not in seen
                        and (target.endswith(".html") or target.endswith("/"))):
                    seen.add(target)
                    queue.append((target, depth + 1))
    finally:
        driver.quit()
        server.shutdown()
    print(f"check_site: {len(opened)} pages opened (depth {args.depth}), {len(checked)} local "
          f"links checked, in {time.time() - t0:.1f} s")
    if failures:
        print("\n".join(failures))
        print(f"check_site: {len(failures)} failures")
        sys.exit(1)
    print("check_site: no broken link, no missing image, no console error")


if __name__ == "__main__":
    main()
