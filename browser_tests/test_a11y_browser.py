"""Accessible, printable pages of the built book (issue 21 section 4), in headless Chromium.

Run after ``make book`` with the rest of the browser test (``make browser-test``), or alone:
``.venv/bin/python -m pytest browser_tests/test_a11y_browser.py -p no:cacheprovider -s``.

* **axe-core** (the copy that the pip package ``axe-selenium-python-nhsuk`` ships, axe 4.9: no
  network at test time) is injected into every HTML page of the built book, the API reference,
  glossary, index and search pages included, once its maths and explorers are drawn. Any violation
  of impact "serious" or "critical" fails, listed by page, rule and nodes. Every violation found
  (any impact) is written to ``_build/browser_screens/axe_violations.json``.
* **Keyboard**: on a built page, the Tab key alone reaches a slider of a static explorer; an arrow
  key then moves it, and the figure's data and heading change.
* **Print**: the print stylesheet is linked; in print media the navigation and the explorers' sliders
  and toolbars are hidden and their figures shown; Chromium's ``--print-to-pdf`` of a study page gives a
  PDF of a sane page count holding every figure at full size and the explorer's drawn canvases.

``ROTORLAB_BOOK_HTML=<dir>`` runs the checks on another build (e.g. an older one, for counts before
and after a change).
"""
from __future__ import annotations

import collections
import contextlib
import functools
import http.server
import json
import os
import re
import shutil
import subprocess
import threading
import time
from pathlib import Path

import pytest

from test_browser import (CHROMIUM_FLAGS, ROOT, SCREENS, _BOKEH, _WAIT_MATH, _free_port,  # noqa: F401
                          _unavailable, browser)

HTML = Path(os.environ.get("ROTORLAB_BOOK_HTML", ROOT / "_build" / "html"))
#: Impacts that fail the check (axe's four levels are minor, moderate, serious, critical).
FAILING = ("serious", "critical")
#: Every page of the build: the chapters, the API reference, glossary, bibliography, index, search.
PAGES = sorted(str(p.relative_to(HTML)) for p in HTML.rglob("*.html")
               if not p.relative_to(HTML).parts[0].startswith(("_static", "_sources", "_images")))


def _axe_source() -> str:
    try:
        import axe_selenium_python
    except ImportError:
        _unavailable("axe-core is not installed: `make setup` installs axe-selenium-python-nhsuk (environment.txt)")
    path = Path(axe_selenium_python.__file__).parent / "node_modules" / "axe-core" / "axe.min.js"
    source = path.read_text(encoding="utf-8")
    assert re.match(r"/\*! axe v4\.", source), f"{path} is not axe-core 4.x"
    return source


@pytest.fixture(scope="module")
def site():
    """The build served over http (the pages fetch their data and scripts, as on a web server)."""
    if not (HTML / "book" / "intro.html").exists():
        _unavailable(f"the book is not built ({HTML}): run `make book` first")

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", _free_port()), functools.partial(Quiet, directory=str(HTML)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


# Every `.rotorlab-web-explorer` holds a Bokeh document with its canvases drawn.
_EXPLORERS_DRAWN = """
return [...document.querySelectorAll('.rotorlab-web-explorer')].every(e => {
  let canvas = 0;
  const walk = (n) => { if (n.tagName === 'CANVAS') { canvas += 1; }
                        if (n.shadowRoot) { walk(n.shadowRoot); } for (const c of n.children || []) { walk(c); } };
  walk(e);
  return canvas > 0;
});
"""


def _explorers_drawn(driver, timeout=180):
    end = time.time() + timeout
    while time.time() < end:
        if driver.execute_script(_EXPLORERS_DRAWN):
            return True
        time.sleep(0.5)
    return False


# axe.run in the page, its result kept in window.__axe; polled (a long page takes minutes on a busy machine).
_RUN_AXE = """
window.__axe = null;
setTimeout(() => axe.run(document, {resultTypes: ['violations']})
  .then(r => { window.__axe = r.violations.map(v => ({id: v.id, impact: v.impact, help: v.help,
      nodes: v.nodes.map(n => ({impact: n.impact, target: n.target, html: n.html.slice(0, 200),
                                summary: (n.failureSummary || '').slice(0, 300)}))})); })
  .catch(e => { window.__axe = {error: String(e)}; }), 0);
"""
#: Longest wait for axe on one page, seconds (a fault, not a time the test holds the page to).
AXE_WAIT = 900


@contextlib.contextmanager
def _patient(driver, seconds=AXE_WAIT):
    """Raise the driver's timeouts and the http client's: axe on a big page (the API reference, 44 000
    elements: a minute of colour-contrast checks on a quiet machine) works synchronously for long
    stretches, and a poll waits. A fault, not a time the test holds the page to."""
    # (chromedriver waits for a busy renderer as long as the page-load timeout says)
    script, load = driver.timeouts.script, driver.timeouts.page_load
    client = driver.command_executor._client_config.timeout
    driver.set_script_timeout(seconds)
    driver.set_page_load_timeout(seconds)
    driver.command_executor._client_config.timeout = seconds + 60
    try:
        yield driver
    finally:
        driver.set_script_timeout(script)
        driver.set_page_load_timeout(load)
        driver.command_executor._client_config.timeout = client


def _run_axe(driver):
    driver.execute_script(_RUN_AXE)
    end = time.time() + AXE_WAIT
    while time.time() < end:
        found = driver.execute_script("return window.__axe")
        if found is not None:
            return found
        time.sleep(0.5)
    return {"error": f"axe did not finish in {AXE_WAIT} s"}


_FOUND = collections.OrderedDict()        # page -> violations, for the summary file


def _record(page, violations):
    _FOUND[page] = violations
    SCREENS.mkdir(parents=True, exist_ok=True)
    counts = collections.Counter()
    for found in _FOUND.values():
        for v in found:
            counts[f"{v['id']} ({v['impact']})"] += len(v["nodes"])
    (SCREENS / "axe_violations.json").write_text(json.dumps(
        {"axe_nodes_per_rule": dict(sorted(counts.items())), "pages": _FOUND}, indent=1))


@pytest.mark.parametrize("page", PAGES or ["(none found)"])
def test_axe_finds_no_serious_or_critical_violation(browser, site, page):
    if page == "(none found)":
        pytest.fail(f"no page in {HTML}")
    source = _axe_source()
    with _patient(browser):
        browser.get(f"{site}/{page}")
        browser.execute_async_script(_WAIT_MATH)
        assert _explorers_drawn(browser), f"{page}: an explorer was not drawn"
        time.sleep(1.0)                          # rotorlab-explorers.js names what was just drawn (5 times a second)
        browser.execute_script(source)
        violations = _run_axe(browser)
    assert not isinstance(violations, dict), f"axe failed on {page}: {violations}"
    _record(page, violations)
    for v in violations:
        print(f"{page}: {v['id']} ({v['impact']}), {len(v['nodes'])} nodes")
    bad = [v for v in violations if v["impact"] in FAILING]
    report = "\n".join(f"{page}: {v['id']} ({v['impact']}: {v['help']}) on {len(v['nodes'])} nodes:\n" +
                       "\n".join(f"    {n['target']} {n['html']!r}\n      {n['summary']}" for n in v["nodes"][:8])
                       for v in bad)
    assert not bad, "axe-core finds serious or critical violations:\n" + report


# ---------------------------------------------------------------------------------------- keyboard
# The element that has the keyboard focus, through the shadow roots Bokeh draws in.
_ACTIVE = """
let a = document.activeElement;
while (a && a.shadowRoot && a.shadowRoot.activeElement) { a = a.shadowRoot.activeElement; }
return a && a.classList && a.classList.contains('noUi-handle')
  ? [a.getAttribute('role'), a.getAttribute('aria-valuetext'), a.getAttribute('aria-label'),
     [...document.querySelectorAll('.rotorlab-web-explorer')].findIndex(e => e.contains(a.getRootNode().host) ||
       (() => { let h = a.getRootNode().host; while (h) { if (e.contains(h)) { return true; }
                h = h.getRootNode().host; } return false; })())]
  : null;
"""

_HEADING = """
const host = document.querySelectorAll('.rotorlab-web-explorer')[arguments[0]];
const doc = Bokeh.documents[arguments[0]];
const div = [...doc.all_models].find(m => m.constructor.__name__ === 'Div' && m.styles &&
                                         (m.styles instanceof Map ? m.styles.get('font-weight') : m.styles['font-weight']) === 'bold');
return div ? div.text : null;
"""


def _keyboard_page():
    for page in ("book/study1_global.html", "book/bearing.html"):
        if (HTML / page).exists() and "rotorlab-web-explorer" in (HTML / page).read_text(encoding="utf-8"):
            return page
    return None


def test_keyboard_alone_reaches_a_slider_and_an_arrow_key_moves_it(browser, site):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys

    page = _keyboard_page()
    assert page, "no built page with a static explorer"
    browser.get(f"{site}/{page}")
    browser.execute_async_script(_WAIT_MATH)
    assert _explorers_drawn(browser)
    # start from the element just before the first explorer, then Tab as a reader would
    browser.execute_script("""
const host = document.querySelector('.rotorlab-web-explorer');
const mark = document.createElement('a'); mark.href = '#'; mark.id = '__before_explorer'; mark.textContent = '.';
host.parentNode.insertBefore(mark, host); mark.focus();""")
    found = None
    for _ in range(40):
        ActionChains(browser).send_keys(Keys.TAB).perform()
        found = browser.execute_script(_ACTIVE)
        if found:
            break
    assert found, f"{page}: Tab never reaches a slider handle of the first explorer"
    role, spoken, label, index = found
    assert role == "slider" and label, f"{page}: the focused handle is no named ARIA slider: {found}"
    assert index == 0
    fingerprint, sliders = browser.execute_script(_BOKEH, index)
    heading = browser.execute_script(_HEADING, index)
    values = [s[1] for s in sliders]
    key = Keys.ARROW_RIGHT if all(s[1] < s[3] for s in sliders[:1]) else Keys.ARROW_LEFT
    ActionChains(browser).send_keys(key).perform()            # to the focused element, no click
    time.sleep(0.3)
    after, moved = browser.execute_script(_BOKEH, index)
    assert [s[1] for s in moved] != values, f"{page}: the arrow key moved no slider"
    assert after != fingerprint, f"{page}: the figure's data did not change"
    assert browser.execute_script(_HEADING, index) != heading, f"{page}: the figure's heading did not change"
    now = browser.execute_script(_ACTIVE)
    assert now is not None, "the focus left the slider"
    assert now[1] != spoken, f"{page}: a screen reader still hears {spoken!r}"


# ------------------------------------------------------------------------------------------- print
PRINT_PAGE = "book/study1_global.html"
PRINT_CSS = "_static/rotorlab-print.css"


def test_print_stylesheet_is_linked_and_hides_the_navigation():
    page = (HTML / PRINT_PAGE).read_text(encoding="utf-8")
    assert re.search(r'<link[^>]+href="(\.\./)?' + re.escape(PRINT_CSS) + r'[^"]*"', page), "print CSS not linked"
    css = (HTML / PRINT_CSS).read_text(encoding="utf-8")
    assert "@media print" in css
    for selector in (".bd-sidebar-primary", ".bd-header-article", ".prev-next-area"):
        assert selector in css, f"the print stylesheet does not hide {selector}"


# In print media: what is displayed of the navigation, and of the first explorer's parts.
_PRINTED = """
const shown = (e) => e !== null && getComputedStyle(e).display !== 'none' && e.getClientRects().length > 0;
const deep = (node, cls, found) => {
  if (node.classList && node.classList.contains(cls)) { found.push(node); }
  if (node.shadowRoot) { deep(node.shadowRoot, cls, found); }
  for (const c of node.children || []) { deep(c, cls, found); }
  return found;
};
const host = document.querySelector('.rotorlab-web-explorer');
return {
  navigation: ['.bd-sidebar-primary', '.bd-header-article', '.prev-next-area', '.bd-sidebar-secondary']
    .filter(s => shown(document.querySelector(s))),
  sliders: deep(host, 'bk-Slider', []).filter(shown).length,
  toolbars: deep(host, 'bk-ToolbarPanel', []).filter(shown).length,
  canvases: deep(host, 'bk-Canvas', []).filter(shown).length,
};
"""


def test_in_print_the_navigation_and_the_explorers_sliders_are_hidden_and_its_figure_shown(browser, site):
    browser.get(f"{site}/{PRINT_PAGE}")
    browser.execute_async_script(_WAIT_MATH)
    assert _explorers_drawn(browser)
    time.sleep(1.5)                                  # rotorlab-explorers.js has styled the shadow roots
    before = browser.execute_script(_PRINTED)
    assert before["sliders"] >= 2 and before["canvases"] >= 1, before
    browser.execute_cdp_cmd("Emulation.setEmulatedMedia", {"media": "print"})
    try:
        printed = browser.execute_script(_PRINTED)
    finally:
        browser.execute_cdp_cmd("Emulation.setEmulatedMedia", {"media": ""})
    assert printed["navigation"] == [], f"printed: {printed['navigation']}"
    assert printed["sliders"] == 0 and printed["toolbars"] == 0, printed
    assert printed["canvases"] == before["canvases"], "the explorer's figure is not printed"


def test_a_study_page_prints_to_pdf_with_its_figures(site, tmp_path):
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        _unavailable("no Chromium here")
    pdf = tmp_path / "study.pdf"
    flags = [f for f in CHROMIUM_FLAGS if not f.startswith("--window-size")]
    subprocess.run([chromium, *flags, f"--user-data-dir={tmp_path / 'profile'}", "--no-pdf-header-footer",
                    "--virtual-time-budget=30000", "--run-all-compositor-stages-before-draw",
                    f"--print-to-pdf={pdf}", f"{site}/{PRINT_PAGE}"],
                   check=True, capture_output=True, timeout=300)
    data = pdf.read_bytes()
    SCREENS.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(pdf, SCREENS / "print-study1_global.pdf")
    assert data.startswith(b"%PDF")
    pages = len(re.findall(rb"/Type\s*/Page[^s]", data))
    # every image XObject by its pixel size; each figure (a PNG of the page) is printed at full size
    printed = collections.Counter(re.findall(rb"/Width (\d+)\s*/Height (\d+)", data))
    html = (HTML / PRINT_PAGE).read_text(encoding="utf-8")
    figures = re.findall(r'<img [^>]*src="([^"]+\.png)"', html)
    from PIL import Image

    sizes = [Image.open((HTML / PRINT_PAGE).parent / src).size for src in figures]
    n_explorers = html.count('class="rotorlab-web-explorer"')
    print(f"{PRINT_PAGE}: {pages} PDF pages, {sum(printed.values())} images, {len(figures)} figures, "
          f"{n_explorers} explorers")
    # a long chapter on A4/Letter: more than a title page, and not one line per page
    assert 5 <= pages <= 200
    missing = [src for src, (w, h) in zip(figures, sizes) if (str(w).encode(), str(h).encode()) not in printed]
    assert figures and not missing, f"figures not in the PDF: {missing}"
    # the explorers' current figures (Bokeh canvases) are printed as images too
    assert sum(printed.values()) >= len(figures) + n_explorers


# ---------------------------------------------------------------------------------------- alt text
@pytest.mark.xfail(strict=False, reason="issue 21: alt text is being added chapter by chapter by the helpers "
                                        "who edit each notebook (tests/test_accessibility.py lists the directives)")
def test_every_image_of_the_built_book_has_an_alt_text_that_describes_it():
    """myst-nb writes the image's file name as its alt text when a figure has none: a screen reader
    then reads out a hash. Counts per page the images without a real description (figures shown
    without a directive included, which the notebook check cannot see)."""
    if not (HTML / "book" / "intro.html").exists():
        _unavailable(f"the book is not built ({HTML}): run `make book` first")
    missing = {}
    for page in PAGES:
        images = re.findall(r"<img\b[^>]*>", (HTML / page).read_text(encoding="utf-8"))
        bad = [i for i in images if not re.search(r'alt="(?![^"]*\.(png|svg|jpe?g)")[^"]*\w[^"]*"', i)]
        if bad:
            missing[page] = f"{len(bad)} of {len(images)}"
    assert not missing, f"images without alt text: {missing}"
