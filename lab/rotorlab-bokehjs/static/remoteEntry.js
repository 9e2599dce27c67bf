// A JupyterLab 4 federated extension written by hand (no build step, no shared modules): one
// plugin that loads BokehJS from this directory while JupyterLab starts. JupyterLab waits for
// the plugin's activation before it opens notebooks, so when a saved notebook is reopened,
// window.Bokeh exists before jupyter_bokeh's widget views are restored from the saved state
// (without it they fail with "Click to show javascript error" until the cell is run again).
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
  var plugin = {
    id: "rotorlab-bokehjs:plugin",
    description: "Load BokehJS before saved widgets are restored.",
    autoStart: true,
    activate: function () {
      if (window.Bokeh !== undefined) { return Promise.resolve(); }
      return FILES.reduce(function (p, f) { return p.then(function () { return load(f); }); }, Promise.resolve())
        .catch(function (e) { console.warn("rotorlab-bokehjs: " + e.message); });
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
