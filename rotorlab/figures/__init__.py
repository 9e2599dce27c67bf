"""Figures, tables and widgets: the top layer of rotorlab, which only reads what the layers below compute.

- :mod:`rotorlab.figures.plotting`, :mod:`rotorlab.figures.plotting_nonlinear` - matplotlib figures
  of the model and of the nonlinear instruments (the result objects' ``.plot()`` methods import them
  lazily);
- :mod:`rotorlab.figures.widgets` and the ``explorers_*`` modules - the book's live explorers
  (ipywidgets), and :mod:`rotorlab.figures.explorers_web` - their precomputed Bokeh versions for the
  static HTML book;
- :mod:`rotorlab.figures.booktables` - the study chapters' tables and claim checks.

Nothing outside this sub-package imports it at module level (``tests/test_layers.py`` checks), so
``import rotorlab`` needs neither ipywidgets nor Bokeh, and the cache's code fingerprint
(:func:`rotorlab.cache.code_fingerprint`) leaves this directory out: a figure's change never
invalidates a computed sweep.
"""
