/* rotorlab: the static explorers (Bokeh documents of rotorlab.figures.explorers_web) for every reader.
 * Loaded by book/_ext/web_pages.py on the pages that hold an explorer. Bokeh draws inside shadow roots,
 * which the page's CSS does not reach, so once an explorer is drawn this script
 * - names each slider handle for assistive technology (aria-label = the slider's title, aria-valuetext =
 *   the value it shows, not the grid index; the handle is already a focusable ARIA slider that the
 *   arrow keys move), and the explorer as a labelled group;
 * - puts a print style sheet into each shadow root: sliders, toolbars and the note about the sliders are
 *   not printed, so that the printout shows the explorer's current figure (see rotorlab-print.css).
 */
(function () {
  "use strict";
  var PRINT = "@media print { .bk-Slider, .bk-ToolbarPanel, .bk-Toolbar, .bk-toolbar, .rotorlab-no-print " +
              "{ display: none !important; } }";

  function shadowRoots(node, found) {
    if (node.shadowRoot) { found.push(node.shadowRoot); shadowRoots(node.shadowRoot, found); }
    var children = node.children || [];
    for (var i = 0; i < children.length; i++) { shadowRoots(children[i], found); }
    return found;
  }

  function text(node) {
    var out = "";
    (function walk(n) {
      if (n.nodeType === 3) { out += n.textContent; }
      if (n.shadowRoot) { walk(n.shadowRoot); }
      var c = n.childNodes || [];
      for (var i = 0; i < c.length; i++) { if (c[i].tagName !== "STYLE") { walk(c[i]); } }
    })(node);
    return out.replace(/\s+/g, " ").trim();
  }

  // The slider steps through grid indices; its title shows the value. A screen reader says the value
  // (aria-valuetext), not the index, kept so as the slider moves.
  function spoken(handle, group) {
    if (handle.__rotorlabSpoken) { return; }
    handle.__rotorlabSpoken = true;
    var update = function () {             // Bokeh redraws the title as the value changes: look it up anew
      var value = group.querySelector(".bk-slider-value");
      var text = value ? value.textContent.trim() : "";
      if (text && handle.getAttribute("aria-valuetext") !== text) { handle.setAttribute("aria-valuetext", text); }
    };
    update();
    new MutationObserver(update).observe(handle, {attributes: true, attributeFilter: ["aria-valuetext"]});
    new MutationObserver(update).observe(group, {childList: true, subtree: true, characterData: true});
  }

  function fix(explorer) {
    var roots = shadowRoots(explorer, []);
    var done = 0;
    roots.forEach(function (root) {
      if (!root.querySelector("style[data-rotorlab-print]")) {
        var style = document.createElement("style");
        style.setAttribute("data-rotorlab-print", "");
        style.textContent = PRINT;
        root.appendChild(style);
      }
      root.querySelectorAll(".noUi-handle").forEach(function (handle) {
        var group = handle.closest(".bk-input-group");
        var title = group && group.querySelector(".bk-slider-title");
        if (title) {
          var name = title.textContent.split(":")[0].trim();
          if (handle.getAttribute("aria-label") !== name) { handle.setAttribute("aria-label", name); }
          spoken(handle, group);
          done += 1;
        }
      });
      root.querySelectorAll(".bk-Div").forEach(function (div) {
        if (/^Precomputed grid/.test(text(div))) { div.classList.add("rotorlab-no-print"); }
      });
    });
    var figure = explorer.querySelector(":scope > div");
    if (figure && !figure.hasAttribute("role")) {
      figure.setAttribute("role", "group");
      figure.setAttribute("aria-label", "Explorer: sliders, then the figure they set and a heading with their values");
    }
    return done;
  }

  function run() {
    var explorers = document.querySelectorAll(".rotorlab-web-explorer");
    var tries = 0;
    (function poll() {
      var handles = 0;
      explorers.forEach(function (e) { handles += fix(e); });
      tries += 1;
      // the explorers of a page are drawn one after another, and Bokeh may draw a slider again (a new
      // handle, unnamed): look five times a second for the first minute, then once a second
      setTimeout(poll, tries < 300 ? 200 : 1000);
    })();
    window.addEventListener("beforeprint", function () { explorers.forEach(fix); });
  }

  if (document.readyState === "loading") { document.addEventListener("DOMContentLoaded", run); } else { run(); }
})();
