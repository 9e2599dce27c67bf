"""Execute every notebook of the book, several at a time, into the jupyter-cache that ``make book`` builds from.

jupyter-book 1.x runs a book's notebooks one after another: on a machine with two cores, one core
waits while the other runs a kernel. Most of a chapter's time is spent starting its kernel,
importing modules and drawing figures, which no cache can skip. This script runs ``--jobs``
kernels at once, each notebook top to bottom in its own kernel, in the notebook's folder.
It uses the same call as jupyter-book's cached execution (jupyter-cache's ``single_nb_execution``,
with the ``timeout`` and ``allow_errors`` of ``_config.yml``), and stores each executed notebook in a
fresh jupyter-cache. ``jupyter-book build`` then runs with ``execute_notebooks: cache``
(``scripts/book_config.py``) and finds every notebook there, keyed on its code cells. So the
book is still computed in full at every ``make book``.

Before the chapters, the study sweeps that several of them read are computed (or, with a warm
cache, read) once, alone (:data:`SHARED_WORK`).

A notebook that fails is not stored, and the script exits with status 1 after printing its
traceback. (jupyter-book would execute it once more, and ``-W`` would fail on it there.)
Anything a notebook writes to stderr stays in its outputs, where the build's
``stderr_output: error`` fails on it as before.

Usage::

    python scripts/execute_book.py [--jobs N] [--cache DIR] [NOTEBOOK ...]

With no notebooks given, it runs those that ``_toc.yml`` lists. It prints each notebook's
time, the sum of those times and the wall time.
"""
from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import nbformat
import yaml
from jupyter_cache import get_cache
from jupyter_cache.base import CacheBundleIn
from jupyter_cache.executors.utils import single_nb_execution

ROOT = Path(__file__).resolve().parents[1]

#: Work that several chapters read from rotorlab's cache: every study sweep (Studies 1-5 and the
#: audit's). It runs once, alone (its sweeps on every core), before the chapters run side by side,
#: so that on a cold cache two kernels never compute the same sweep at once, and no chapter's
#: cell waits for a sweep that another is computing. With a warm cache it only reads the entries
#: (about 2 s).
SHARED_WORK = ("from rotorlab.figures import booktables as bt\n"
               "bt.audit_sweeps()\n"
               "bt.study5_extra_sweeps()\n")


def toc_notebooks(root: Path = ROOT) -> list[Path]:
    """The ``.ipynb`` files that ``_toc.yml`` lists (its root and every chapter), in the order of the book."""
    toc = yaml.safe_load((root / "_toc.yml").read_text())
    files = [toc["root"]] + [c["file"] for part in toc.get("parts", []) for c in part["chapters"]]
    return [root / f"{f}.ipynb" for f in files if (root / f"{f}.ipynb").exists()]


def _code_size(path: Path) -> int:
    """Characters of code in a notebook: the order of submission, largest first, so that the
    longest chapters do not start last and leave one core idle at the end."""
    nb = nbformat.read(path, as_version=4)
    return sum(len(c.source) for c in nb.cells if c.cell_type == "code")


def execute_one(path: str, timeout: int, allow_errors: bool):
    """Run one notebook (in a worker process); returns ``(path, executed notebook or None, seconds, error)``."""
    nb = nbformat.read(path, as_version=4)
    result = single_nb_execution(nb, cwd=str(Path(path).parent), timeout=timeout, allow_errors=allow_errors,
                                 meta_override=True)
    if result.err is not None:
        return path, None, result.time, result.exc_string or repr(result.err)
    return path, result.nb, result.time, None


def prepare_shared_work(code: str = SHARED_WORK, log=print) -> float:
    """Run ``code`` (:data:`SHARED_WORK`) in a fresh Python process; returns its wall time (s).

    Raises ``RuntimeError`` with the process's output if it fails.
    """
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    if done.returncode != 0:
        raise RuntimeError(f"the shared work failed (status {done.returncode}):\n{done.stdout}{done.stderr}")
    elapsed = time.perf_counter() - start
    log(f"shared work (the study sweeps, through rotorlab's cache): {elapsed:.1f} s")
    return elapsed


def execute_book(notebooks, cache_dir, *, jobs: int = 2, timeout: int = 300, allow_errors: bool = False,
                 log=print) -> dict:
    """Execute ``notebooks`` ``jobs`` at a time and store each in a new jupyter-cache at ``cache_dir``.

    Returns ``{"seconds": {path: s}, "failed": {path: traceback}, "wall": s}``. An existing cache at
    ``cache_dir`` is removed first: every notebook runs again, whatever ran before.
    """
    if int(jobs) < 1:
        raise ValueError(f"jobs must be an integer >= 1, got {jobs!r}")
    notebooks = sorted((Path(p).resolve() for p in notebooks), key=_code_size, reverse=True)
    cache_dir = Path(cache_dir)
    if cache_dir.exists():
        shutil.rmtree(cache_dir)
    cache = get_cache(str(cache_dir))
    seconds, failed = {}, {}
    start = time.perf_counter()
    with ProcessPoolExecutor(max_workers=int(jobs)) as pool:
        futures = [pool.submit(execute_one, str(p), timeout, allow_errors) for p in notebooks]
        for future in as_completed(futures):
            path, nb, elapsed, error = future.result()
            name = os.path.relpath(path, ROOT)
            seconds[name] = elapsed
            if error is not None:
                failed[name] = error
                log(f"{name}: FAILED after {elapsed:.2f} s")
                continue
            cache.cache_notebook_bundle(CacheBundleIn(nb, path, data={"execution_seconds": elapsed}),
                                        check_validity=False, overwrite=True)
            log(f"{name}: executed in {elapsed:.2f} s")
    wall = time.perf_counter() - start
    log(f"executed {len(seconds)} notebooks, {int(jobs)} at a time: {wall:.1f} s wall, "
        f"{sum(seconds.values()):.1f} s summed over the notebooks")
    return {"seconds": seconds, "failed": failed, "wall": wall}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("notebooks", nargs="*")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--cache", default=str(ROOT / "_build" / ".jupyter_cache"))
    parser.add_argument("--no-shared-work", action="store_true",
                        help="skip the study sweeps computed before the chapters (SHARED_WORK)")
    args = parser.parse_args(argv)
    execute = yaml.safe_load((ROOT / "_config.yml").read_text()).get("execute", {})
    notebooks = args.notebooks or toc_notebooks()
    if not args.no_shared_work and not args.notebooks and args.jobs > 1:
        prepare_shared_work()
    report = execute_book(notebooks, args.cache, jobs=args.jobs, timeout=int(execute.get("timeout", 300)),
                          allow_errors=bool(execute.get("allow_errors", False)))
    for name, trace in report["failed"].items():
        print(f"\n---- {name} failed ----\n{trace}", file=sys.stderr)
    return 1 if report["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
