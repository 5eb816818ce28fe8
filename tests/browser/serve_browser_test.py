#!/usr/bin/python3
"""glint serve in a real browser (headless Chromium driven by Selenium).

usage: serve_browser_test.py GLINT_EXE SOURCE_DIR WORK_DIR [SCREENSHOT.png]

Opens the page of `glint serve` on a 640x480 scene and checks, pixel for pixel (idiff), that
the page's image equals `glint render`; moves the shininess slider and checks that the page
says it re-shaded and that the image equals `glint render --set shininess=V`; picks a pixel on
the ball and one on the floor and checks their object and material names; chooses another
shading model from the menu and moves the height slider (a full render, said so), each equal to
`glint render --set ...`; writes an error into the scene file and checks the page shows the
located diagnostic exactly as `glint check` prints it; fixes it and checks the image returns.
Prints the slider-to-new-image latency (measured in the browser: from the input event to the
new image's load event) and the server-side frame time, on that scene and on a copy of the
1080p bench scene with a shininess and a camera param, for the re-shade and the render path.
Exits 77 (skipped) when Chromium, chromedriver, Selenium or idiff is missing.
"""
import json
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
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select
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
param model = phong
param height = 1
material blue { ambient [0.05 0.1 0.2]  diffuse $tint  specular [1 1 1]  shininess $shininess }
material floor { diffuse [0.6 0.6 0.6] }
light key spot { position [2 4 3]  direction [-0.5 -1 -0.6]  cutoff 30deg  exponent 20 }
object ball  { icosphere 4  material blue  shading $model  translate [0 $height 0] }
object floor { plane 32  scale 5  material floor  shading blinn_phong }
"""
BROKEN = SCENE.replace("material blue  shading", "material bleu  shading")
BROKEN_LINE = 12  # the ball's
RESHADED = r"re-shaded in [0-9.]+ ms \(only shading changed\)"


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

    def status(self):
        return self.d.find_element(By.ID, "status").text

    def server_frame(self):
        """The server's record of the current frame: mode, why, milliseconds, times."""
        with urllib.request.urlopen(self.base + "frame") as r:
            return json.load(r)

    def change(self, name, value, event):
        """Sets control `name` to `value`, fires `event` ("input" for a slider, "change" for a
        menu) and waits for the new image; returns (input-to-image-load ms, the value the
        control holds)."""
        before = self.frame()
        self.d.execute_script(
            "const s=document.getElementById(arguments[0]), i=document.getElementById('image');"
            "window.glint_t1=0; i.addEventListener('load', () => {"
            " window.glint_t1=performance.now(); }, {once: true});"
            "s.value=arguments[1]; window.glint_t0=performance.now();"
            "s.dispatchEvent(new Event(arguments[2]));", name, str(value), event)
        self.wait_image_after(before)
        self.wait(lambda: self.d.execute_script("return window.glint_t1 > 0"), "image load")
        ms = self.d.execute_script("return window.glint_t1 - window.glint_t0")
        return ms, self.d.find_element(By.ID, name).get_attribute("value")

    def move_slider(self, name, value):
        return self.change(name, value, "input")

    def pick(self, dx, dy):
        """Clicks the image (dx, dy) CSS pixels from its centre; the pick's text."""
        self.d.execute_script("document.getElementById('pick').textContent = ''")
        ActionChains(self.d).move_to_element_with_offset(
            self.d.find_element(By.ID, "image"), dx, dy).click().perform()
        self.wait(lambda: self.d.find_element(By.ID, "pick").text != "", "the picked pixel")
        return self.d.find_element(By.ID, "pick").text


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
              "--window-size=1040,760"):
        o.add_argument(a)
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)


def latencies(page, name, values, mode, check):
    """Moves slider `name` through `values`; the browser and server milliseconds of each move,
    checking that every frame took the path `mode` ("reshade" or "render")."""
    browser_ms, frames = [], []
    for v in values:
        ms, _ = page.move_slider(name, v)
        f = page.server_frame()
        check(f["mode"] == mode, f"{name}={v}: {f['mode']} ({f['why']}), as expected {mode}")
        browser_ms.append(ms)
        frames.append(f)
    return browser_ms, frames


def report(what, path, browser_ms, frames):
    steps = ", ".join("%s %.0f" % (k, statistics.median(f["times"][k] for f in frames))
                      for k in ("load", "shade", "colour", "write"))
    print("slider-to-new-image latency, %s (%s path): median %.0f ms in the browser (min %.0f, "
          "max %.0f, %d moves); server-side frame median %.0f ms (%s)" %
          (what, path, statistics.median(browser_ms), min(browser_ms), max(browser_ms),
           len(browser_ms), statistics.median(f["milliseconds"] for f in frames), steps))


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

    def same_as_cli(page, name, sets, what):
        page.image_to(os.path.join(WORK, name + ".png"))
        args = [a for kv in sets for a in ("--set", kv)]
        run("render", scene, "-q", *args, "-o", os.path.join(WORK, name + "_cli.png"))
        check(same_pixels(os.path.join(WORK, name + ".png"),
                          os.path.join(WORK, name + "_cli.png")),
              what + ": the image equals glint render " + " ".join(args))

    server, url = start_server(scene)
    d = browser()
    try:
        page = Page(d, url)
        d.get(url)
        page.wait_image_after(0)
        check(re.fullmatch(r"rendered in [0-9.]+ ms \(the first frame\)", page.status())
              is not None, "the first frame says it rendered: " + page.status())
        same_as_cli(page, "first", [], "the first frame")

        ms, sent = page.move_slider("shininess", 64)
        check(re.fullmatch(RESHADED, page.status()) is not None,
              "the shininess slider re-shaded and the page says so: " + page.status())
        same_as_cli(page, "shininess", [f"shininess={sent}"], "after the shininess slider")
        check(d.find_element(By.ID, "setargs").get_attribute("value") ==
              f"--set shininess={sent}", "Copy as --set shows the override")

        d.find_element(By.ID, "light").send_keys("key")
        picked = page.pick(0, 200)  # near the bottom edge: the floor
        check(re.match(r"pixel 3[12]\d 4\d\d of image \d+, light key\n"
                       r"object floor, material floor \(front face\)\n", picked) is not None,
              "the picked pixel on the floor:\n" + picked)
        picked = page.pick(0, 0)  # the centre: the ball
        check(re.match(r"pixel 3[12]\d 2[34]\d of image \d+, light key\n"
                       r"object ball, material blue \(front face\)\n", picked) is not None
              and "diffuse.R" in picked and "specular.R" in picked and "light.n_dot_l" in picked,
              "the picked pixel on the ball: its names and layers:\n" + picked)

        menu = Select(d.find_element(By.ID, "model"))
        check([o.text for o in menu.options] ==
              ["flat", "flat_provoking", "gouraud", "phong", "blinn_phong", "gooch", "cel"]
              and menu.first_selected_option.text == "phong",
              "the shading model param is a menu of the models, phong chosen")
        before = page.frame()
        menu.select_by_visible_text("cel")
        page.wait_image_after(before)
        check(re.fullmatch(RESHADED, page.status()) is not None,
              "another shading model re-shades: " + page.status())
        same_as_cli(page, "cel", [f"shininess={sent}", "model=cel"], "after choosing cel")
        shown_image = page.frame()
        page.wait(lambda: f" of image {shown_image}, " in d.find_element(By.ID, "pick").text,
                  "the pick read again from the new image")
        check(d.find_element(By.ID, "pick").text.startswith(
              picked.split(" of image ")[0] + f" of image {shown_image}, light key\n"
              "object ball, material blue"), "the picked pixel follows the new image")

        ms, height = page.move_slider("height", 1.2)
        check(re.fullmatch(r'rendered in [0-9.]+ ms \(the geometry of object "ball" changed\)',
                           page.status()) is not None,
              "the height slider renders in full and the page says why: " + page.status())
        same_as_cli(page, "height", [f"shininess={sent}", "model=cel", f"height={height}"],
                    "after the height slider")

        # Measured without a pick to follow (its re-shade with layers could fall into a move).
        d.execute_script("picked = null")
        small_reshade = latencies(page, "shininess", [16, 96, 48, 112, 24, 80, 40], "reshade",
                                  check)
        small_render = latencies(page, "height", [1.1, 0.9, 1.3, 1.0, 1.2], "render", check)
        page.move_slider("shininess", 64)  # what the screenshot shows
        if SCREENSHOT:
            d.save_screenshot(SCREENSHOT)

        good = page.frame()
        with open(scene, "w") as f:
            f.write(BROKEN)
        expected = run("check", "-q", scene).stderr
        page.wait(lambda: d.find_element(By.ID, "diagnostics").text != "", "a diagnostic")
        shown = d.execute_script("return document.getElementById('diagnostics').textContent")
        check(shown == expected and f":{BROKEN_LINE}:" in shown,
              "the page shows the diagnostic as glint check prints it:\n" + shown)
        check(page.frame() == good, "the last good image stays")

        with open(scene, "w") as f:
            f.write(SCENE)
        page.wait_image_after(good)
        check(d.execute_script("return document.getElementById('diagnostics').textContent")
              == "", "the diagnostic is cleared once fixed")
        values = [f"{n}={d.find_element(By.ID, n).get_attribute('value')}"
                  for n in ("shininess", "model", "height")]
        same_as_cli(page, "fixed", values, "once fixed")
    finally:
        d.quit()
        server.terminate()
        server.wait()

    # The 1080p bench scene, with a shininess param (seven of its materials) and the camera's
    # distance as params.
    bench_src = os.path.join(SOURCE, "tests/conformance/glint/bench.glint")
    bench = os.path.join(WORK, "bench_param.glint")
    text = open(bench_src).read()
    text = text.replace("image {", "param shininess = 32\nparam distance = 19.5551\nimage {", 1)
    text = text.replace("shininess 32 }", "shininess $shininess }")
    text = text.replace("position [0 0 19.5551]", "position [0 0 $distance]")
    with open(bench, "w") as f:
        f.write(text)
    checked = run("check", "-q", bench)
    if checked.returncode != 0:
        sys.exit("FAIL: the bench copy does not load:\n" + checked.stderr)
    server, url = start_server(bench)
    d = browser()
    try:
        page = Page(d, url)
        d.get(url)
        page.wait_image_after(0)
        big_reshade = latencies(page, "shininess", [64, 16, 96, 48, 112], "reshade", check)
        big_render = latencies(page, "distance", [20, 19], "render", check)
        f = page.server_frame()
    finally:
        d.quit()
        server.terminate()
        server.wait()

    report("640x480 scene", "re-shade", *small_reshade)
    report("640x480 scene", "render", *small_render)
    report("1920x1080 bench scene", "re-shade", *big_reshade)
    report("1920x1080 bench scene", "render", *big_render)
    if failures:
        print(f"{len(failures)} checks failed")
        sys.exit(1)


main()
