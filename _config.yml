title: "rotorlab: nonlinear rotor dynamics in maneuvering flight"
author: The rotorlab authors
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv/*", "_build/*", "tests/*", "benchmarks/*", ".numba_cache/*", ".rotorlab_cache/*", "README.md"]

execute:
  execute_notebooks: force
  timeout: 300
  allow_errors: false
  stderr_output: error

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist

sphinx:
  config:
    nb_execution_show_tb: true
    suppress_warnings: ["mystnb.unknown_mime_type"]
