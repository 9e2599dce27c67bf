"""Figures, tables and widgets: the top layer of rotorlab, which only reads what the layers below compute.

- :mod:`rotorlab.figures.plotting`, :mod:`rotorlab.figures.plotting_nonlinear` - matplotlib figures
  of the model and of the nonlinear instruments (the result objects' ``.plot()`` methods import them
  lazily);
- the book's explorers: :mod:`rotorlab.figures.explorers_states` describes each explorer of the model
  and study chapters once (its sliders, its state function, its panels), and
  :mod:`rotorlab.figures.explorers_web` draws it with Bokeh, precomputed on a grid for the static HTML
  book and live in a kernel (:class:`~rotorlab.figures.widgets.ModalExplorer` and
  :class:`~rotorlab.figures.explorers_study.StudyExplorer` are two of these live explorers, for code);
  the core-course chapters' explorers (:mod:`rotorlab.figures.explorers_core`,
  :mod:`rotorlab.figures.explorers_design`) redraw a matplotlib figure
  (:class:`rotorlab.figures.widgets.Explorer`); all share the controls of
  :mod:`rotorlab.figures.explorers_controls`;
- :mod:`rotorlab.figures.booktables` - the study chapters' tables and claim checks;
  :mod:`rotorlab.figures.study_sweeps` - the sweeps they read, defined once;
  :mod:`rotorlab.figures.audit_tables` - the audit's verdicts on those sweeps.

Nothing outside this sub-package imports it at module level (``tests/test_layers.py`` checks), so
``import rotorlab`` needs neither ipywidgets nor Bokeh, and the cache's code fingerprint
(:func:`rotorlab.cache.code_fingerprint`) leaves this directory out: a figure's change never
invalidates a computed sweep.
"""
