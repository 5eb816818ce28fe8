#!/usr/bin/python3
"""glint serve in a real browser (headless Chromium driven by Selenium).

usage: serve_browser_test.py GLINT_EXE SOURCE_DIR WORK_DIR [SCREENSHOT.png]

Opens the page of `glint serve` on a 640x480 scene and checks, pixel for pixel (idiff), that
the page's image equals `glint render`; moves the shininess slider and checks the image equals
`glint render --set shininess=V`; writes an error into the scene file and checks the page shows
the located diagnostic exactly as `glint check` prints it; fixes it and checks the image
returns. Prints the slider-to-new-image latency on that scene and on a copy of the 1080p bench
scene with a shininess param. Exits 77 (skipped) when Chromium, chromedriver, Selenium or
idiff is missing.
"""
import os
import re
import shutil
import statistics
import subprocess
import sys
import time
import urllib.request

SKIP = 77
GLINT, SOURCE, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
SCREENSHOT = sys.argv[4] if len(sys.argv) > 4 else None

for tool in ("/usr/bin/chromium", "/usr/bin/chromedriver"):
    if not os.path.exists(tool):
        print(f"skipped: {tool} is missing (scripts/install-deps.sh installs it)")
        sys.exit(SKIP)
if shutil.which("idiff") is None:
    print("skipped: idiff (openimageio-tools) is missing")
    sys.exit(SKIP)
try:
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import WebDriverWait
except ImportError:
    print("skipped: python3-selenium is missing")
    sys.exit(SKIP)

# Longest wait for one render to reach the page: the 1080p bench scene on a loaded CI machine.
RENDER_TIMEOUT_S = 120

SCENE = """glint 1
image  { size 640 480  samples 1  background [0.05 0.05 0.08] }
camera { position [0 1.5 5]  look_at [0 0.5 0]  fov 45deg }
ambient [0.2 0.2 0.2]
param shininess = 32
param tint = [0.2 0.4 0.9]
material blue { ambient [0.05 0.1 0.2]  diffuse $tint  specular [1 1 1]  shininess $shininess }
material floor { diffuse [0.6 0.6 0.6] }
light key spot { position [2 4 3]  direction [-0.5 -1 -0.6]  cutoff 30deg  exponent 20 }
object ball  { icosphere 4  material blue  shading phong  translate [0 1 0] }
object floor { plane 32  scale 5  material floor  shading blinn_phong }
"""
BROKEN_LINE = "object ball  { icosphere 4  material bleu  shading phong  translate [0 1 0] }"


def run(*args):
    return subprocess.run([GLINT, *args], capture_output=True, text=True)


def same_pixels(png_a, png_b):
    r = subprocess.run(["idiff", "-fail", "0", "-failpercent", "0", png_a, png_b],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout, r.stderr)
    return r.returncode == 0


class Page:
    def __init__(self, driver, base):
        self.d, self.base = driver, base

    def frame(self):
        return int(self.d.find_element(By.ID, "frame").text or 0)

    def wait(self, cond, what):
        WebDriverWait(self.d, RENDER_TIMEOUT_S, poll_frequency=0.01).until(
            lambda d: cond(), message=what)

    def wait_image_after(self, serial):
        """Waits for an image newer than `serial` to be shown and loaded."""
        self.wait(lambda: self.frame() > serial and self.d.execute_script(
            "const i=document.getElementById('image'); return i.complete && i.naturalWidth>0"
            " && i.src.endsWith('v='+document.getElementById('frame').textContent)"),
            f"a new image after {serial}")

    def image_to(self, path):
        src = self.d.find_element(By.ID, "image").get_attribute("src")
        with urllib.request.urlopen(src) as r, open(path, "wb") as f:
            f.write(r.read())

    def move_slider(self, name, value):
        """Sets the slider and returns (slider-to-image-load ms, the value the page sent)."""
        before = self.frame()
        self.d.execute_script(
            "const s=document.getElementById(arguments[0]), i=document.getElementById('image');"
            "window.glint_t1=0; i.addEventListener('load', () => {"
            " window.glint_t1=performance.now(); }, {once: true});"
            "s.value=arguments[1]; window.glint_t0=performance.now();"
            "s.dispatchEvent(new Event('input'));", name, str(value))
        self.wait_image_after(before)
        self.wait(lambda: self.d.execute_script("return window.glint_t1 > 0"), "image load")
        ms = self.d.execute_script("return window.glint_t1 - window.glint_t0")
        return ms, self.d.find_element(By.ID, name).get_attribute("value")


def start_server(scene):
    p = subprocess.Popen([GLINT, "serve", scene, "--port", "0"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    m = re.search(r"(http://127\.0\.0\.1:\d+/)", line)
    if not m:
        p.kill()
        sys.exit(f"FAIL: no URL in glint serve's first line: {line!r} {p.stderr.read()}")
    return p, m.group(1)


def browser():
    o = Options()
    o.binary_location = "/usr/bin/chromium"
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--disable-gpu",
              "--window-size=1040,600"):
        o.add_argument(a)
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)


def latencies(page, values):
    out = []
    for v in values:
        ms, _ = page.move_slider("shininess", v)
        out.append(ms)
    return out


def main():
    os.makedirs(WORK, exist_ok=True)
    scene = os.path.join(WORK, "live.glint")
    with open(scene, "w") as f:
        f.write(SCENE)
    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    server, url = start_server(scene)
    d = browser()
    try:
        page = Page(d, url)
        d.get(url)
        page.wait_image_after(0)
        page.image_to(os.path.join(WORK, "page.png"))
        run("render", scene, "-q", "-o", os.path.join(WORK, "cli.png"))
        check(same_pixels(os.path.join(WORK, "page.png"), os.path.join(WORK, "cli.png")),
              "the page's image equals glint render")

        ms, sent = page.move_slider("shininess", 64)
        page.image_to(os.path.join(WORK, "page64.png"))
        run("render", scene, "-q", "--set", f"shininess={sent}", "-o",
            os.path.join(WORK, "cli64.png"))
        check(same_pixels(os.path.join(WORK, "page64.png"), os.path.join(WORK, "cli64.png")),
              f"after the slider, the image equals glint render --set shininess={sent}")
        check(d.find_element(By.ID, "setargs").get_attribute("value") ==
              f"--set shininess={sent}", "Copy as --set shows the override")
        check(d.find_element(By.ID, "status").text.startswith("render in "),
              "the page says how the frame was made and its time")

        d.find_element(By.ID, "light").send_keys("key")
        d.find_element(By.ID, "image").click()  # the centre: the ball
        page.wait(lambda: d.find_element(By.ID, "pick").text != "", "the picked pixel")
        picked = d.find_element(By.ID, "pick").text
        check(re.match(r"pixel 3[12]\d 2[34]\d, light key\n", picked) is not None and "diffuse.R" in picked
              and "specular.R" in picked, "the picked pixel's layers:\n" + picked)

        small = latencies(page, [16, 96, 48, 112, 24, 80, 40])
        if SCREENSHOT:
            d.save_screenshot(SCREENSHOT)

        good = page.frame()
        with open(scene, "w") as f:
            f.write(SCENE.replace(SCENE.splitlines()[9], BROKEN_LINE))
        expected = run("check", "-q", scene).stderr
        page.wait(lambda: d.find_element(By.ID, "diagnostics").text != "", "a diagnostic")
        shown = d.execute_script("return document.getElementById('diagnostics').textContent")
        check(shown == expected and ":10:" in shown,
              "the page shows the diagnostic as glint check prints it:\n" + shown)
        check(page.frame() == good, "the last good image stays")

        with open(scene, "w") as f:
            f.write(SCENE)
        page.wait_image_after(good)
        check(d.execute_script("return document.getElementById('diagnostics').textContent")
              == "", "the diagnostic is cleared once fixed")
        page.image_to(os.path.join(WORK, "fixed.png"))
        last = d.find_element(By.ID, "shininess").get_attribute("value")
        run("render", scene, "-q", "--set", f"shininess={last}", "-o",
            os.path.join(WORK, "cli_fixed.png"))
        check(same_pixels(os.path.join(WORK, "fixed.png"), os.path.join(WORK, "cli_fixed.png")),
              "the image returns")
    finally:
        d.quit()
        server.terminate()
        server.wait()

    # The 1080p bench scene, with a shininess param for the slider.
    bench_src = os.path.join(SOURCE, "tests/conformance/glint/bench.glint")
    bench = os.path.join(WORK, "bench_param.glint")
    text = open(bench_src).read()
    text = text.replace("ambient [0.1 0.1 0.1]\n", "ambient [0.1 0.1 0.1]\nparam shininess = 32\n", 1)
    text = text.replace("shininess 32 }", "shininess $shininess }")
    with open(bench, "w") as f:
        f.write(text)
    server, url = start_server(bench)
    d = browser()
    try:
        page = Page(d, url)
        d.get(url)
        page.wait_image_after(0)
        big = latencies(page, [64, 16, 96])
    finally:
        d.quit()
        server.terminate()
        server.wait()

    print("slider-to-new-image latency, 640x480 scene (render path): median %.0f ms "
          "(min %.0f, max %.0f, %d moves)" % (statistics.median(small), min(small), max(small),
                                              len(small)))
    print("slider-to-new-image latency, 1920x1080 bench scene (render path): median %.0f ms "
          "(min %.0f, max %.0f, %d moves)" % (statistics.median(big), min(big), max(big),
                                              len(big)))
    if failures:
        print(f"{len(failures)} checks failed")
        sys.exit(1)


main()
