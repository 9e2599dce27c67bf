// A JupyterLab 4 federated extension written by hand (no build step, no shared modules): one
// plugin that loads BokehJS from this directory while JupyterLab starts. JupyterLab waits for
// the plugin's activation before it opens notebooks, so when a saved notebook is reopened,
// window.Bokeh exists before jupyter_bokeh's widget views are restored from the saved state
// (without it they fail with "Click to show javascript error" until the cell is run again).
//
// It also works around a race in ipywidgets' JupyterLab manager (5.0.x): when the reopened
// notebook's kernel connects, the manager announces "restored" after asking the kernel for its
// (no) widgets, while the notebook's saved models are still being created (that restore waits on
// a second kernel round trip first), so outputs rendered in between say "Error displaying widget:
// model not found". The plugin makes the widget renderer try again for up to 10 s before it
// gives up, by which time the saved models exist.
var _JUPYTERLAB;
(function () {
  "use strict";
  _JUPYTERLAB = _JUPYTERLAB || {};
  var here = (document.currentScript && document.currentScript.src || "").replace(/[^/]*$/, "");
  var FILES = ["bokeh.min.js", "bokeh-gl.min.js", "bokeh-widgets.min.js", "bokeh-tables.min.js"];
  function load(file) {
    return new Promise(function (resolve, reject) {
      var s = document.createElement("script");
      s.src = here + file;
      s.onload = resolve;
      s.onerror = function () { reject(new Error("could not load " + s.src)); };
      document.head.appendChild(s);
    });
  }
  var NOT_FOUND = "Error displaying widget: model not found";
  function patchWidgetRenderer() {
    var manager = window._JUPYTERLAB && window._JUPYTERLAB["@jupyter-widgets/jupyterlab-manager"];
    if (!manager) { return Promise.resolve(); }
    return manager.get("./extension").then(function (factory) {
      var Renderer = factory().WidgetRenderer;
      if (!Renderer || Renderer.prototype.__rotorlabRetry) { return; }
      var render = Renderer.prototype.renderModel;
      Renderer.prototype.renderModel = function (model) {
        var self = this;
        var attempt = function (n) {
          return render.call(self, model).then(function () {
            if (n > 0 && self.node.textContent === NOT_FOUND) {
              return new Promise(function (r) { setTimeout(r, 250); }).then(function () { return attempt(n - 1); });
            }
          });
        };
        return attempt(40);
      };
      Renderer.prototype.__rotorlabRetry = true;
    }).catch(function (e) { console.warn("rotorlab-bokehjs: widget renderer not patched: " + e.message); });
  }
  var plugin = {
    id: "rotorlab-bokehjs:plugin",
    description: "Load BokehJS before saved widgets are restored; retry widgets whose saved model is not yet made.",
    autoStart: true,
    activate: function () {
      var bokeh = window.Bokeh !== undefined ? Promise.resolve() :
        FILES.reduce(function (p, f) { return p.then(function () { return load(f); }); }, Promise.resolve())
          .catch(function (e) { console.warn("rotorlab-bokehjs: " + e.message); });
      return Promise.all([bokeh, patchWidgetRenderer()]);
    }
  };
  _JUPYTERLAB["rotorlab-bokehjs"] = {
    init: function () { return Promise.resolve(); },
    get: function (module) {
      if (module === "./extension") {
        return Promise.resolve(function () { return { __esModule: true, default: plugin }; });
      }
      return Promise.reject(new Error("Module " + module + " does not exist in container."));
    }
  };
})();
