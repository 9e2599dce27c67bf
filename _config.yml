# Jupyter Book 1.x configuration of the rotorlab book.
# Build: `make book`: scripts/execute_book.py runs the notebooks in parallel into _build/.jupyter_cache,
# then jupyter-book build -W -n --keep-going reads them (_build/_config_book.yml: this file with
# execute_notebooks: cache). Every warning is an error. `jupyter-book build .` alone executes here (force).
title: "rotorlab: nonlinear rotor dynamics in maneuvering flight"
author: The rotorlab authors
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "tests/*", "benchmarks/*", ".numba_cache/*", ".rotorlab_cache/*", ".pytest_cache/*", ".venv-verify/*", "verify/*", "README.md"]

# Chapters are stored without outputs and executed at every build.
execute:
  execute_notebooks: force
  timeout: 300            # seconds per cell
  allow_errors: false     # a cell error fails the build
  stderr_output: error    # so does anything written to stderr (e.g. a RuntimeWarning)

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist

bibtex_bibfiles:
  - book/references.bib

html:
  favicon: book/_ext/favicon.svg
  use_multitoc_numbering: true
  home_page_in_navbar: true

# Download buttons (.ipynb source and PDF print) are on by default in sphinx-book-theme.
# Launch buttons (sphinx-book-theme 1.3) appear on the notebook pages when a launch service URL
# below is set AND repository.url names a GitHub/GitLab repository; with a service URL but an empty
# repository.url the theme fails, and without a repository key at all jupyter-book falls back to
# its own repository (executablebooks/jupyter-book). So both stay empty until the book is public:
# then set repository.url (e.g. https://github.com/OWNER/rotorlab) and binderhub_url
# (https://mybinder.org, which builds binder/) or jupyterhub_url (a hub with nbgitpuller).
# Until then, run the notebooks locally with `make lab`.
repository:
  url: ""                 # https://github.com/OWNER/rotorlab once public
  path_to_book: ""        # the chapters' paths (book/...) are relative to the repository root
  branch: main
launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: ""       # https://mybinder.org once repository.url is set
  jupyterhub_url: ""      # e.g. https://hub.example.edu (needs nbgitpuller on the hub)

sphinx:
  extra_extensions:
    - sphinx_exercise
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
    # MathJax 3 served from the book's _static (offline): sets mathjax_path, copies the files.
    - sphinx-mathjax-offline
  local_extensions:
    rotorlab_xref: book/_ext
    numpy_glue: book/_ext
    numpydoc_names: book/_ext
    # BokehJS for the static explorers from _static, no widget state, no duplicate scripts.
    web_pages: book/_ext
  config:
    nb_execution_show_tb: true
    mathjax_path: mathjax/tex-chtml.js
    suppress_warnings: ["mystnb.unknown_mime_type"]
    # A matplotlib explorer of the core chapters (rotorlab.figures.widgets.Explorer) offers a live
    # widget view, and its figure with a note that the sliders need a live kernel (HTML, PNG):
    # JupyterLab shows the widget, the static book the figure. A plain ipywidget (no HTML or PNG
    # view) is unaffected; the Bokeh explorers (explorers_web) carry their own HTML.
    nb_mime_priority_overrides:
      - ["html", "application/vnd.jupyter.widget-view+json", 55]
    # Markdown that a cell prints (the generated tables) is parsed as MyST, so tables work.
    nb_render_markdown_format: myst
    bibtex_default_style: plain
    bibtex_reference_style: author_year
    math_eqref_format: "({number})"
    numfig_secnum_depth: 1
    # API reference (book/api.md): autodoc + numpydoc docstrings via napoleon.
    autodoc_typehints: none
    autodoc_member_order: bysource
    autodoc_default_options:
      members: true
    napoleon_google_docstring: false
    napoleon_numpy_docstring: true
    napoleon_use_ivar: true
    napoleon_use_rtype: false
    napoleon_preprocess_types: false
    # The numpydoc types ("ndarray", "float, optional", "shape (n_dof, n_modes)", "rad/s",
    # '"table1"') are plain words, not documented objects; third-party classes are not
    # linked because the build is offline (no intersphinx).
    nitpick_ignore_regex:
      - ["py:class", "optional|array_like|ndarray|scalar|callable|shape|n_\\w+|sequence|iterable|Path"]
      # shape dimensions: "shape (n, d)"
      - ["py:class", "[A-Za-z]|\\d+"]
      - ["py:class", "(matplotlib|numpy|scipy|sympy|ipywidgets)[. ].*"]
      - ["py:class", "\\{?\"[^\"]*\"\\}?|\\{?'[^']*'\\}?"]
      - ["py:class", "[A-Za-z]+(/[A-Za-z0-9^.]+)+"]
