"""Write a build configuration of the book: ``_config.yml`` with a few settings changed.

``make book`` and ``make book-student`` build from such a file in ``_build/``. ``make book`` sets
``execute_notebooks: cache``, so jupyter-book takes the outputs that ``scripts/execute_book.py`` has
just computed. ``make book-student`` also sets sphinx-exercise's ``hide_solutions``. Nothing else
changes, except the local extensions' paths: jupyter-book reads them relative to the config file,
so they are rewritten for the new file's folder.

Usage::

    python scripts/book_config.py OUT [--execute MODE] [--cache DIR] [--hide-solutions]
"""
from __future__ import annotations

import argparse
import os
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def book_config(out, *, execute: str = "", cache: str = None, hide_solutions: bool = False) -> dict:
    """``_config.yml`` with the given changes, written to ``out``; returns the written config.

    ``execute``: jupyter-book's ``execute_notebooks`` (empty: as in ``_config.yml``); ``cache``: the
    jupyter-cache folder (absolute path; ``None``: as in ``_config.yml``).
    """
    out = Path(out).resolve()
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    if hide_solutions:
        config["sphinx"]["config"]["hide_solutions"] = True
    if cache is not None:
        config["execute"]["cache"] = str(cache)
    if execute:
        if execute not in ("auto", "force", "cache", "off", "inline"):
            raise ValueError(f"execute must be one of auto, force, cache, off, inline; got {execute!r}")
        config["execute"]["execute_notebooks"] = execute
    for name, path in config["sphinx"].get("local_extensions", {}).items():
        config["sphinx"]["local_extensions"][name] = os.path.relpath(ROOT / path, out.parent)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(yaml.safe_dump(config, sort_keys=False, allow_unicode=True))
    return config


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--execute", default="")
    parser.add_argument("--cache", default=None)
    parser.add_argument("--hide-solutions", action="store_true")
    args = parser.parse_args(argv)
    book_config(args.out, execute=args.execute, cache=args.cache, hide_solutions=args.hide_solutions)


if __name__ == "__main__":
    main()
