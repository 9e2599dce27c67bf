"""The built book and a live JupyterLab, driven in a real browser (headless Chromium via selenium).

Run after ``make book``: ``make browser-test``. Checks, over a local http server:

* every chapter page: no console errors, no raw ``\\(`` or ``$$`` left in the visible text
  once MathJax (served from the book) has typeset it;
* every static explorer: moving each slider (a key press on its handle, as a reader
  does) changes the data the figure draws;
* one live notebook in JupyterLab: run all, move a slider, the figure's data changes
  within the latency target; save, reopen, no "model not found".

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
import warnings
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run", "--window-size=1300,1100"]
#: Release-to-new-figure targets of the live explorers, s (the issue's: model 0.3, study 0.5).
LIVE_TARGET = {"model": 0.3, "study": 0.5}
#: Load average per core above which a latency is measured and reported but not asserted (other
#: processes, not the explorer, then set the time).
OVERLOAD = 1.5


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
PAGE_WEIGHT = 8e6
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
        browser.save_screenshot(str(tmp_path / f"{Path(page).name}-{index}.png"))
    assert not _errors(browser), _errors(browser)


# ------------------------------------------------------------------------------------ live notebook
# Walk the shadow roots below `node` (Bokeh draws in them) and collect the text.
_DEEP_TEXT = """
window.__deepText = (node) => {
  let out = '';
  const walk = (n) => {
    if (n.nodeType === 3) { out += n.textContent; }
    if (n.shadowRoot) { walk(n.shadowRoot); }
    for (const c of n.childNodes || []) { walk(c); }
  };
  walk(node);
  return out;
};
"""

# Press ArrowRight on the first slider handle of the explorer output; resolve with the seconds
# until the figure's text (its heading, which states the slider values) changes.
_MOVE = """
const done = arguments[arguments.length - 1];
const area = [...document.querySelectorAll('.jp-OutputArea-output')].find(o => o.querySelector('.widget-slider'));
const handle = area.querySelectorAll('.widget-slider .noUi-handle')[arguments[0]];
const figure = area.querySelector('.widget-vbox').lastElementChild;    // the jupyter_bokeh figure
const before = window.__deepText(figure);
const t0 = performance.now();
handle.dispatchEvent(new KeyboardEvent('keydown', {key: arguments[1], bubbles: true}));
const poll = () => {
  if (window.__deepText(figure) !== before) { done((performance.now() - t0) / 1000); }
  else if (performance.now() - t0 > 20000) { done(-1); }
  else { setTimeout(poll, 5); }
};
poll();
"""


_SHOW_EXPLORER = """
const s = document.querySelector('.widget-slider');
if (s) { s.closest('.jp-Cell').scrollIntoView(); }
"""


@pytest.fixture()
def jupyterlab(tmp_path):
    import requests

    overrides = Path(sys.prefix) / "share" / "jupyter" / "lab" / "settings" / "overrides.json"
    overrides.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(ROOT / "lab" / "overrides.json", overrides)
    shutil.copyfile(ROOT / "book" / "bearing.ipynb", tmp_path / "bearing.ipynb")
    for name in ("references.bib",):
        shutil.copyfile(ROOT / "book" / name, tmp_path / name)
    port, token = _free_port(), "rotorlab-browser-test"
    cmd = [sys.executable, "-m", "jupyterlab", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
           f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={tmp_path}"]
    if os.geteuid() == 0:
        cmd.append("--allow-root")
    env = dict(os.environ, JUPYTER_CONFIG_DIR=str(tmp_path / ".jupyter"), PYTHONPATH=str(ROOT))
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


def test_live_notebook_updates_in_place_and_reopens_without_model_not_found(browser, jupyterlab, tmp_path):
    import requests
    from selenium.webdriver.common.by import By

    lab, token = jupyterlab["url"], jupyterlab["token"]
    browser.get(f"{lab}/lab/tree/bearing.ipynb?token={token}")
    assert _wait(browser, "return document.querySelector('.jp-Notebook .jp-Cell') !== null", 90), "no notebook"
    assert _wait(browser, "return document.querySelector('.jp-Notebook-ExecutionIndicator, .jp-KernelStatus') "
                          "!== null", 60)
    time.sleep(3)                                             # the kernel starts
    browser.find_element(By.XPATH, "//div[contains(@class,'lm-MenuBar-itemLabel') and text()='Run']").click()
    browser.find_element(By.XPATH, "//li[contains(@class,'lm-Menu-item')]"
                                   "[.//div[contains(@class,'lm-Menu-itemLabel') and text()='Run All Cells']]").click()
    found = _wait(browser, "const a = [...document.querySelectorAll('.jp-OutputArea-output')]"
                           ".find(o => o.querySelector('.widget-slider')); "
                           "return a !== undefined && a.querySelector('.bk-Canvas, .bk-root, [class*=bk]') !== null "
                           "|| (a !== undefined && a.innerHTML.length > 2000)", 300)
    assert found, "the live explorer did not appear: " + browser.find_element(By.TAG_NAME, "body").text[-1500:]
    time.sleep(2)
    browser.execute_script(_SHOW_EXPLORER)
    browser.execute_script(_DEEP_TEXT)
    browser.execute_async_script(_MOVE, 2, "ArrowRight")            # a first move, not timed
    seconds = []
    for k in range(9):                                              # each slider in turn, there and back
        s = browser.execute_async_script(_MOVE, k % 3, "ArrowRight" if (k // 3) % 2 else "ArrowLeft")
        assert s > 0, "moving the slider did not change the figure"
        seconds.append(s)
        time.sleep(0.3)
    median = statistics.median(seconds)
    print(f"live update, release to new figure: median {median:.3f} s of {[round(s, 3) for s in seconds]}")
    (tmp_path / "live_update_seconds.json").write_text(json.dumps(seconds))
    browser.save_screenshot(str(tmp_path / "live.png"))
    load = os.getloadavg()[0] / (os.cpu_count() or 1)
    if load > OVERLOAD:
        warnings.warn(f"latency not asserted: the machine is overloaded (load {load:.1f} per core); "
                      f"median {median:.3f} s, target {LIVE_TARGET['model']} s")
    else:
        assert median <= LIVE_TARGET["model"], f"median update {median:.3f} s > {LIVE_TARGET['model']} s"

    # save, stop the kernel (its widget models die with it), reopen
    saved = jupyterlab["dir"] / "bearing.ipynb"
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
    for kernel in requests.get(f"{lab}/api/kernels?token={token}").json():
        requests.delete(f"{lab}/api/kernels/{kernel['id']}?token={token}")
    browser.refresh()
    assert _wait(browser, "return document.querySelector('.jp-Notebook .jp-Cell') !== null", 90)
    time.sleep(5)
    _wait(browser, "return document.querySelectorAll('.widget-slider').length > 0", 30)
    browser.execute_script(_SHOW_EXPLORER)
    time.sleep(5)
    text = browser.execute_script("return document.body.innerText")
    browser.save_screenshot(str(tmp_path / "reopened.png"))
    assert "model not found" not in text
    # Known gap: the sliders come back from the saved widget state, but jupyter_bokeh's figure view
    # is restored before BokehJS has loaded, and shows its "javascript error" box until the cell is run.
    if "javascript error" in text:
        warnings.warn("reopened notebook: the explorer's sliders are restored, its Bokeh figure needs the cell re-run")
    assert _wait(browser, "return document.querySelectorAll('.widget-slider').length > 0", 30), \
        "the reopened notebook does not show the explorer"
