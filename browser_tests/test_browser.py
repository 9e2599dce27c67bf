"""The built book and a live JupyterLab, driven in a real browser (headless Chromium via selenium).

Run after ``make book``: ``make browser-test``. Checks, over a local http server:

* every chapter page: no console errors, no raw ``\\(`` or ``$$`` left in the visible text
  once MathJax (served from the book) has typeset it;
* every static explorer: moving each slider (a key press on its handle, as a reader
  does) changes the data the figure draws;
* one live notebook in JupyterLab: run all, move each explorer's sliders, the figure changes
  in place; save, reopen, no "model not found", the last figures drawn again.

No test asserts a time (a busy machine must not fail CI): the live latencies, and a baseline
round trip through the same widget comm measured in the same run, are written to
``_build/browser_screens/live_update_seconds.json``; ``benchmarks/live_latency.py`` runs this
test and holds them against the targets.

Skips with a message where Chromium or chromedriver is missing, or the book is not
built; fails instead when the environment variable ``CI`` is set.
"""
from __future__ import annotations

import functools
import http.server
import json
import os
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run", "--window-size=1300,1100"]
#: Where the screenshots go (each static explorer after its slider moves; each live explorer after its
#: moves and after the notebook is reopened), and the live timings as JSON.
SCREENS = ROOT / "_build" / "browser_screens"


def _unavailable(reason):
    if os.environ.get("CI"):
        pytest.fail(f"{reason} (CI is set: the browser test must run)")
    pytest.skip(reason)


def _chapter_pages():
    import yaml

    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [c["file"] for c in part.get("chapters", [])]
    return files


@pytest.fixture(scope="module")
def browser():
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver_path = shutil.which("chromedriver")
    if not chromium or not driver_path:
        _unavailable("no Chromium here: install Debian's chromium and chromium-driver to run the browser test")
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    profile = tempfile.mkdtemp(prefix="rotorlab-chromium-")
    options.add_argument(f"--user-data-dir={profile}")
    options.binary_location = chromium
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(driver_path), options=options)
    driver.set_script_timeout(60)
    yield driver
    driver.quit()
    shutil.rmtree(profile, ignore_errors=True)


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def book_url():
    if not (HTML / "book" / "intro.html").exists():
        _unavailable(f"the book is not built ({HTML}): run `make book` first")
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(HTML))

    class Quiet(handler.func):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", _free_port()),
                                             functools.partial(Quiet, directory=str(HTML)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


def _errors(driver):
    return [e["message"] for e in driver.get_log("browser") if e["level"] == "SEVERE"]


#: Largest weight of a chapter page with everything it loads (its explorers' data, BokehJS, MathJax), bytes.
#: Study 2 is the heaviest (8.03 MB measured): its explorer holds 168 states, speed x H at both clearances.
PAGE_WEIGHT = 9e6
_WEIGHT = """
const nav = performance.getEntriesByType('navigation')[0];
return performance.getEntriesByType('resource').reduce((s, r) => s + (r.decodedBodySize || 0),
                                                      nav ? nav.decodedBodySize : 0);
"""

_WAIT_MATH = """
const done = arguments[arguments.length - 1];
const ready = () => (window.MathJax && MathJax.startup && MathJax.startup.promise)
  ? MathJax.startup.promise.then(() => done(true)) : done(false);
if (document.readyState === "complete") { ready(); } else { window.addEventListener("load", ready); }
"""


@pytest.mark.parametrize("page", _chapter_pages())
def test_chapter_page_has_no_console_error_and_no_raw_maths(browser, book_url, page):
    browser.get(f"{book_url}/{page}.html")
    browser.execute_async_script(_WAIT_MATH)
    text = browser.execute_script("return document.querySelector('main, article, body').innerText")
    assert "\\(" not in text and "$$" not in text, f"raw TeX on {page}"
    assert not _errors(browser), f"console errors on {page}: {_errors(browser)}"
    title = browser.title
    assert "\\(" not in title and "$" not in title
    weight = browser.execute_script(_WEIGHT)
    print(f"{page}: page weight {weight / 1e6:.2f} MB")
    assert weight <= PAGE_WEIGHT, f"{page} weighs {weight / 1e6:.1f} MB with what it loads"


# In the Bokeh document of explorer `index` on the page: the slider handles (inside shadow roots)
# and a fingerprint of every data source.
_BOKEH = """
const index = arguments[0];
const doc = Bokeh.documents[index];          // one document per explorer, in page order
const models = [...doc.all_models];
const sources = models.filter(m => m.constructor.__name__ === 'ColumnDataSource');
const column = (d, k) => (d instanceof Map ? d.get(k) : d[k]);
const names = (d) => (d instanceof Map ? [...d.keys()] : Object.keys(d));
const fingerprint = JSON.stringify(sources.map(s => names(s.data).map(k => {
  const a = Array.from(column(s.data, k)); return [a.length, a.slice(0, 64)]; })));
const sliders = models.filter(m => m.constructor.__name__ === 'Slider').map(s => [s.name, s.value, s.start, s.end]);
return [fingerprint, sliders];
"""

_HANDLES = """
const host = document.querySelectorAll('.rotorlab-web-explorer')[arguments[0]];
const found = [];
const walk = (node) => {
  if (node.shadowRoot) { walk(node.shadowRoot); }
  for (const child of node.children || []) {
    if (child.classList && child.classList.contains('noUi-handle')) { found.push(child); }
    walk(child);
  }
};
walk(host);
return found;
"""


def _static_explorer_pages():
    pages = []
    for page in _chapter_pages():
        path = HTML / f"{page}.html"
        if path.exists() and "rotorlab-web-explorer" in path.read_text(encoding="utf-8"):
            pages.append(page)
    return pages or ["(none found)"]


@pytest.mark.parametrize("page", _static_explorer_pages())
def test_every_slider_of_every_static_explorer_changes_the_plotted_data(browser, book_url, page, tmp_path):
    from selenium.webdriver.common.keys import Keys

    if page == "(none found)":
        pytest.fail("no static explorer in the built book")
    browser.get(f"{book_url}/{page}.html")
    browser.execute_async_script(_WAIT_MATH)
    n = browser.execute_script("return document.querySelectorAll('.rotorlab-web-explorer').length")
    assert n >= 1
    for index in range(n):
        handles = browser.execute_script(_HANDLES, index)
        fingerprint, sliders = browser.execute_script(_BOKEH, index)
        assert len(handles) == len(sliders) >= 2
        for k, (handle, (name, value, start, end)) in enumerate(zip(handles, sliders)):
            browser.execute_script("arguments[0].scrollIntoView({block: 'center'});", handle)
            handle.send_keys(Keys.ARROW_LEFT if value >= end else Keys.ARROW_RIGHT)
            time.sleep(0.2)
            after, moved = browser.execute_script(_BOKEH, index)
            assert moved[k][1] != value, f"{page}: slider {name} did not move"
            assert after != fingerprint, f"{page}: moving {name} did not change the plotted data"
            fingerprint = after
        SCREENS.mkdir(parents=True, exist_ok=True)
        browser.save_screenshot(str(SCREENS / f"static-{Path(page).name}-{index}.png"))
    assert not _errors(browser), _errors(browser)


# ------------------------------------------------------------------------------------ live notebook
#: Every live explorer of the book, built as its chapter builds it (the same call on the same base
#: point, so that its grid comes from the cache the book's build filled): latency family, chapter,
#: the chapter's names the call uses, the call (verbatim from the chapter, which a test checks).
LIVE_EXPLORERS = [
    ("model", "modal_verification", "RPM = 2 * np.pi / 60",
     'web_explorer("modal", support_stiffness=2.5e6, speed=2000 * RPM)'),
    ("model", "bearing", "", 'web_explorer("bearing", clearance=5e-5, n_balls=9, contact_stiffness=5e9, offset=6e-5)'),
    ("model", "maneuver", "", 'web_explorer("maneuver", H=0.4, yaw_rate=0.05)'),
    ("model", "newmark", "", 'web_explorer("newmark", beta=0.25, gamma=0.5, steps_per_period=20)'),
    ("model", "jeffcott", "",
     'web_explorer("jeffcott", speed=750.0, clearance=2e-5, damping_ratio=0.02, cage="frozen")'),
    ("model", "other_maneuvers", "SPEED = 1000.0",
     'web_explorer("maneuvers", kind="pull_up", H=1.0, rate=0.05, speed=SPEED)'),
    ("study", "study1_global", "",
     'web_explorer("study", study=1, n_jobs=2, speed=1000.0, H=0.0, clearance=5e-6, contact_stiffness=5e9, n_balls=9)'),
    ("study", "study2_load_factor", "",
     'web_explorer("study", study=2, n_jobs=2, speed=1200.0, H=1.5, clearance=5e-6, contact_stiffness=5e9, n_balls=9)'),
    ("study", "study3_bearing_parameters", "SPEED, CLEARANCE = bt.STUDY3_SPEED, bt.SMALL",
     'web_explorer("study", study=3, n_jobs=2, speed=SPEED, H=0.0, clearance=CLEARANCE, contact_stiffness=5e9, n_balls=9)'),
]
#: The explorers the chapters drive from code, live Bokeh explorers without a grid (every move computes):
#: the modal chapter's, and the study chapters' with "continue from the last run" ticked, as Study 1's
#: exercise runs it (family "code": no latency target, each move of the study explorer is a simulation).
LIVE_EXPLORERS += [
    ("code", "modal_verification", "from rotorlab.figures.widgets import ModalExplorer\nRPM = 2 * np.pi / 60",
     "ModalExplorer(support_stiffness=2.5e6, speed=2000 * RPM)"),
    ("code", "study1_global", "from rotorlab.figures.explorers_study import StudyExplorer",
     "StudyExplorer(speed=1000.0, clearance=5e-6, continuation=True)"),
]
#: ROTORLAB_LIVE_BEFORE=<a checkout of older rotorlab code>: measure the same explorers as that code
#: displays them, latency only (for a before/after comparison; nothing is asserted, the reopening is
#: not checked). The older code must have every explorer above.
BEFORE = os.environ.get("ROTORLAB_LIVE_BEFORE")
if os.environ.get("ROTORLAB_LIVE_ONLY"):        # a comma-separated list of chapters, to debug a few
    LIVE_EXPLORERS = [e for e in LIVE_EXPLORERS if e[1] in os.environ["ROTORLAB_LIVE_ONLY"].split(",")]
#: Timed slider moves per explorer (after one untimed), cycling through its sliders.
MOVES = 6
#: Seconds a move may take before the test calls it lost, by family (a generous bound, not a target:
#: a move of the code-driven study explorer runs the rotor, and the machine may be loaded).
MOVE_SECONDS = {"model": 20, "study": 20, "code": 55, "baseline": 20}
#: The baseline, last in the live notebook: a slider whose move sets a label through the same widget comm
#: and kernel, with no computation, so that each explorer's latency can be read as a ratio to the round
#: trip of this run (``benchmarks/live_latency.py``).
BASELINE = ("baseline", "baseline", "import ipywidgets as widgets",
            "_slider = widgets.IntSlider(value=0, min=0, max=100, description='baseline')\n"
            "_label = widgets.HTML('0')\n"
            "_slider.observe(lambda change: setattr(_label, 'value', str(change['new'])), 'value')\n"
            "widgets.VBox([_slider, _label])")


def test_the_live_notebook_builds_the_explorers_as_the_chapters_do():
    if BEFORE:
        pytest.skip("ROTORLAB_LIVE_BEFORE is set: the explorers of older code")
    for family, chapter, setup, call in LIVE_EXPLORERS:
        source = (ROOT / "book" / f"{chapter}.ipynb").read_text()
        assert json.dumps(call)[1:-1] in source, f"{chapter} no longer calls {call}"


def _name(family, chapter, call):
    """An explorer's name in the timings and screenshots: its chapter, and its class if the chapter drives it
    from code (a chapter may have both)."""
    return f"{chapter}-{call.split('(')[0]}" if family == "code" else chapter


def _live_notebook(path):
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_code_cell("import numpy as np\nfrom rotorlab.figures import booktables as bt\n"
                                              "from rotorlab.figures.explorers_web import web_explorer"))
    for family, chapter, setup, call in LIVE_EXPLORERS + [BASELINE]:
        nb.cells.append(nbformat.v4.new_markdown_cell(f"{chapter} ({family})"))
        nb.cells.append(nbformat.v4.new_code_cell(f"{setup}\n{call}".strip()))
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, path)


# Walk the shadow roots below `node` (Bokeh draws in them) and collect the text; count canvases.
_DEEP = """
window.__deepText = (node) => {
  let out = '';
  const walk = (n) => {
    if (n.tagName === 'STYLE' || n.tagName === 'SCRIPT') { return; }
    if (n.nodeType === 3) { out += n.textContent; }
    if (n.tagName === 'IMG') { out += n.src; }           // a PNG explorer's figure
    if (n.shadowRoot) { walk(n.shadowRoot); }
    for (const c of n.childNodes || []) { walk(c); }
  };
  walk(node);
  return out;
};
window.__canvases = (node) => {
  let count = 0;
  const walk = (n) => {
    if (n.tagName === 'CANVAS' || n.tagName === 'IMG') { count += 1; }
    if (n.shadowRoot) { walk(n.shadowRoot); }
    for (const c of n.children || []) { walk(c); }
  };
  walk(node);
  return count;
};
window.__areas = () => [...document.querySelectorAll('.jp-OutputArea-output')]
  .filter(o => o.querySelector('.widget-slider'));
window.__figure = (i) => window.__areas()[i].querySelector('.widget-vbox').lastElementChild;
"""

# Press an arrow key on slider handle `k` of explorer `i` (right, unless the handle is at its end, or
# `arguments[2]` says left and it can go left); resolve with the seconds until the figure's text (its
# heading, which states every slider value, and is the last thing an update sets) changes, or -1 after
# `arguments[3]` seconds.
_MOVE = """
const [i, k, left, cap] = arguments;
const done = arguments[arguments.length - 1];
const area = window.__areas()[i];
const handles = area.querySelectorAll('.widget-slider .noUi-handle');
const handle = handles[k % handles.length];
const now = +handle.getAttribute('aria-valuenow'), lo = +handle.getAttribute('aria-valuemin'),
      hi = +handle.getAttribute('aria-valuemax');
const key = (now >= hi || (left && now > lo)) ? 'ArrowLeft' : 'ArrowRight';
const figure = window.__figure(i);
const before = window.__deepText(figure);
const t0 = performance.now();
handle.dispatchEvent(new KeyboardEvent('keydown', {key: key, bubbles: true}));
const poll = () => {
  if (window.__deepText(figure) !== before) { done((performance.now() - t0) / 1000); }
  else if (performance.now() - t0 > cap * 1000) { done(-1); }
  else { setTimeout(poll, 5); }
};
poll();
"""


@pytest.fixture()
def jupyterlab(tmp_path):
    import importlib.util

    import requests

    spec = importlib.util.spec_from_file_location("lab_install", ROOT / "lab" / "install.py")
    lab_install = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(lab_install)
    lab_install.install(Path(sys.prefix))            # saved widget state; BokehJS loaded at start-up
    _live_notebook(tmp_path / "live_explorers.ipynb")
    port, token = _free_port(), "rotorlab-browser-test"
    cmd = [sys.executable, "-m", "jupyterlab", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
           f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={tmp_path}"]
    if os.geteuid() == 0:
        cmd.append("--allow-root")
    env = dict(os.environ, JUPYTER_CONFIG_DIR=str(tmp_path / ".jupyter"), PYTHONPATH=BEFORE or str(ROOT))
    log = open(tmp_path / "lab.log", "w")
    proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, cwd=tmp_path)
    url = f"http://127.0.0.1:{port}"
    for _ in range(120):
        try:
            if requests.get(f"{url}/api/status?token={token}", timeout=2).ok:
                break
        except requests.RequestException:
            pass
        time.sleep(0.5)
    else:
        proc.terminate()
        pytest.fail("JupyterLab did not start: " + (tmp_path / "lab.log").read_text()[-2000:])
    yield {"url": url, "token": token, "dir": tmp_path}
    proc.terminate()
    try:
        proc.wait(timeout=20)
    except subprocess.TimeoutExpired:
        proc.kill()
    log.close()


def _wait(driver, script, timeout, *args):
    end = time.time() + timeout
    while time.time() < end:
        value = driver.execute_script(script, *args)
        if value:
            return value
        time.sleep(0.5)
    return None


def _show(driver, i):
    driver.execute_script("window.__areas()[arguments[0]].closest('.jp-Cell').scrollIntoView({block: 'start'});", i)


def test_every_live_explorer_updates_in_place_and_a_reopened_notebook_shows_the_last_figures(
        browser, jupyterlab, tmp_path):
    import requests
    from selenium.webdriver.common.by import By

    n = len(LIVE_EXPLORERS)                 # the explorers; the baseline's area is the last, number n
    timed = LIVE_EXPLORERS + [BASELINE]
    SCREENS.mkdir(parents=True, exist_ok=True)
    lab, token = jupyterlab["url"], jupyterlab["token"]
    browser.get(f"{lab}/lab/tree/live_explorers.ipynb?token={token}")
    assert _wait(browser, "return document.querySelector('.jp-Notebook .jp-Cell') !== null", 90), "no notebook"
    assert _wait(browser, "return window.Bokeh !== undefined", 60), "BokehJS was not loaded at start-up"
    assert _wait(browser, "return document.querySelector('.jp-Notebook-ExecutionIndicator, .jp-KernelStatus') "
                          "!== null", 60)
    time.sleep(3)                                             # the kernel starts
    browser.find_element(By.XPATH, "//div[contains(@class,'lm-MenuBar-itemLabel') and text()='Run']").click()
    browser.find_element(By.XPATH, "//li[contains(@class,'lm-Menu-item')]"
                                   "[.//div[contains(@class,'lm-Menu-itemLabel') and text()='Run All Cells']]").click()
    browser.execute_script(_DEEP)
    tic = time.time()
    found = _wait(browser, "return window.__areas().length === arguments[0] + 1 && window.__areas()"
                           ".slice(0, arguments[0]).every((a, i) => window.__canvases(window.__figure(i)) > 0)",
                  400, n)
    assert found, "the live explorers did not appear: " + browser.find_element(By.TAG_NAME, "body").text[-1500:]
    print(f"live notebook: {n} explorers drawn {time.time() - tic:.1f} s after Run All")
    time.sleep(2)
    results = {}
    for i, (family, chapter, setup, call) in enumerate(timed):
        chapter = _name(family, chapter, call)
        _show(browser, i)
        time.sleep(0.5)
        cap = MOVE_SECONDS[family]
        browser.execute_async_script(_MOVE, i, 0, False, cap)    # a first move, not timed
        seconds = []
        for k in range(MOVES):                                   # each slider in turn, there and back
            s = browser.execute_async_script(_MOVE, i, k, (k // 3) % 2 == 1, cap)
            assert s > 0, f"{chapter}: moving slider {k} did not change the figure"
            seconds.append(round(s, 3))
            time.sleep(0.3)
        load = os.getloadavg()[0] / (os.cpu_count() or 1)
        results[chapter] = {"family": family, "median_s": statistics.median(seconds), "seconds": seconds,
                            "load_per_core": round(load, 2)}
        print(f"live update, {chapter} ({family}): median {results[chapter]['median_s']:.3f} s of {seconds}, "
              f"load {load:.2f} per core")
        browser.save_screenshot(str(SCREENS / f"live-{chapter}.png"))
    base = results["baseline"]["median_s"]
    for r in results.values():
        r["ratio_to_baseline"] = round(r["median_s"] / base, 2)
    # the timings are data for benchmarks/live_latency.py; nothing here asserts a time
    (SCREENS / f"live_update_seconds{'_before' if BEFORE else ''}.json").write_text(json.dumps(results, indent=1))
    if BEFORE:
        return

    # the last figures, as drawn; let the explorers bring their saved documents up to date, then save
    time.sleep(5)
    last = [browser.execute_script("return window.__deepText(window.__figure(arguments[0]))", i) for i in range(n)]
    saved = jupyterlab["dir"] / "live_explorers.ipynb"
    stamp = saved.stat().st_mtime
    browser.find_element(By.CSS_SELECTOR, "[data-jp-item-name='save'] button, "
                                          "jp-button[data-command='docmanager:save']").click()
    for _ in range(60):
        if saved.stat().st_mtime != stamp:
            break
        time.sleep(0.5)
    time.sleep(1)
    meta = json.loads(saved.read_text())["metadata"]
    assert "widgets" in meta, "the saved notebook holds no widget state"
    for kernel in requests.get(f"{lab}/api/kernels?token={token}").json():    # no kernel: saved state only
        requests.delete(f"{lab}/api/kernels/{kernel['id']}?token={token}")
    browser.refresh()
    assert _wait(browser, "return document.querySelector('.jp-Notebook .jp-Cell') !== null", 90)
    browser.execute_script(_DEEP)
    drawn = _wait(browser, "return window.__areas().length === arguments[0] + 1 && window.__areas()"
                           ".slice(0, arguments[0]).every((a, i) => window.__canvases(window.__figure(i)) > 0)",
                  60, n)
    text = browser.execute_script("return document.body.innerText")
    for i, (family, chapter, setup, call) in enumerate(LIVE_EXPLORERS):
        if browser.execute_script("return window.__areas().length") > i:
            _show(browser, i)
            time.sleep(0.5)
            browser.save_screenshot(str(SCREENS / f"reopened-{_name(family, chapter, call)}.png"))
    outputs = browser.execute_script("return [...document.querySelectorAll('.jp-Cell')].map((c, i) => "
                                     "[i, (c.querySelector('.jp-InputArea') || c).innerText.slice(0, 60), "
                                     "[...c.querySelectorAll('.jp-OutputArea-output')].map(o => "
                                     "o.innerText.slice(0, 80))])")
    failed = [o for o in outputs if any("model not found" in t or "javascript error" in t for t in o[2])]
    assert "model not found" not in text, f"reopened: {failed}"
    assert "javascript error" not in text, f"a reopened explorer's figure failed to draw: {failed}"
    assert drawn, "the reopened notebook does not draw every explorer's figure"
    for i, (family, chapter, setup, call) in enumerate(LIVE_EXPLORERS):
        now = browser.execute_script("return window.__deepText(window.__figure(arguments[0]))", i)
        assert now == last[i], f"{_name(family, chapter, call)}: the reopened figure is not the last one drawn: {now[:300]!r} != {last[i][:300]!r}"
