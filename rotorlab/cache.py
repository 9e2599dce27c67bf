"""On-disk cache of computed arrays: one ``.npz`` file per entry, arrays and metadata together, never pickle.

An entry is keyed by the SHA-256 of a canonical JSON description of *every* input
that affects it, together with ``rotorlab.__version__``, the versions of numpy and
numba, and a fingerprint of rotorlab's computing modules (all but the presentation
sub-package :mod:`rotorlab.figures` and the claim data :mod:`rotorlab.paper`), so that a change
of model, solver, instrument code or numerical library can never return stale numbers. Inputs are described exactly: floats by their shortest
round-trip decimal form, arrays by the hash of their bytes, dataclasses (such as
:class:`rotorlab.Rotor`) field by field, functions by their module and name.

Directory: the ``directory`` argument, else the environment variable
``ROTORLAB_CACHE_DIR`` (the Makefile sets it to ``.rotorlab_cache`` in the
project), else ``~/.cache/rotorlab``.

An entry is one file, ``<key>.npz``: the arrays, plus a record ``__entry__`` (JSON
text as a uint8 array) holding the format, the key, the inputs, the metadata, the
names, dtypes and shapes of the arrays, and **one checksum**: the SHA-256 of the
record's other fields and of exactly the array bytes written. The file is written to
a temporary name and renamed, so a reader sees a whole entry or none, whatever other
processes write to the same key at the same time. A read checks everything; a
corrupt, edited or mismatched entry is reported with a :class:`CacheWarning`,
deleted, and treated as missing, so the caller recomputes it.

A cache that cannot be written (read-only, full, a directory where a file should
be) is not an error: it is reported once per :class:`Cache` with a
:class:`CacheWarning`, and the caller computes without it. Temporary files left by
killed writers are removed after :data:`STALE_TMP_SECONDS`.

Examples
--------
>>> import tempfile, numpy as np
>>> c = Cache(tempfile.mkdtemp(), namespace="demo")
>>> key = c.key({"speed": 1000.0, "values": np.arange(3.0)})
>>> c.load(key) is None
True
>>> c.save(key, {"x": np.ones(3)}, meta={"note": "demo"})
>>> arrays, meta = c.load(key)
>>> arrays["x"].tolist(), meta["note"]
([1.0, 1.0, 1.0], 'demo')
"""
from __future__ import annotations

import ast
import dataclasses
import functools
import hashlib
import json
import math
import os
import re
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

from . import _version

#: Version of the on-disk layout (2: one file per entry, one checksum).
FORMAT = 2
#: Name of the record inside an entry's ``.npz``.
RECORD = "__entry__"
#: Age after which a ``.tmp`` file in the cache is a leftover of a killed writer, s.
STALE_TMP_SECONDS = 3600.0


class CacheWarning(UserWarning):
    """A cache entry was unreadable or did not match its key, and will be recomputed."""


def default_directory() -> Path:
    """``$ROTORLAB_CACHE_DIR`` if set, else ``~/.cache/rotorlab``."""
    env = os.environ.get("ROTORLAB_CACHE_DIR")
    return Path(env).expanduser() if env else Path.home() / ".cache" / "rotorlab"


def canonical(obj):
    """A JSON-serialisable description of ``obj`` that identifies it exactly.

    Raises
    ------
    ValueError
        For objects it cannot describe faithfully (so that nothing is cached under
        an ambiguous key).
    """
    if obj is None or isinstance(obj, (bool, str)):
        return obj
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        x = float(obj)
        return x if math.isfinite(x) else {"__float__": repr(x)}
    if isinstance(obj, np.ndarray):
        a = np.ascontiguousarray(obj)
        if a.dtype == object:
            raise ValueError("cannot key an object array")
        return {"__array__": hashlib.sha256(a.tobytes()).hexdigest(), "dtype": a.dtype.str,
                "shape": list(a.shape)}
    if isinstance(obj, (list, tuple)):
        return [canonical(x) for x in obj]
    if isinstance(obj, dict):
        return {str(k): canonical(v) for k, v in sorted(obj.items(), key=lambda kv: str(kv[0]))}
    if isinstance(obj, Path):
        return str(obj)
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        out = {"__class__": f"{type(obj).__module__}.{type(obj).__qualname__}"}
        for f in dataclasses.fields(obj):
            if f.compare:
                out[f.name] = canonical(getattr(obj, f.name))
        return out
    if callable(obj) and hasattr(obj, "__qualname__"):
        return {"__callable__": f"{getattr(obj, '__module__', '?')}.{obj.__qualname__}"}
    raise ValueError(f"cannot build a cache key from an object of type {type(obj).__name__}")


#: The models and the computations whose results the cache keeps (the rotor and its parts, the
#: Jeffcott rotor and the oracles; sweeps, runs, orbits, exponents, ODE checks): the fingerprint
#: covers them and every module of rotorlab they import, directly or not.
COMPUTING_ROOTS = ("elements", "bearing", "assembly", "presets", "maneuvers", "loads", "jeffcott", "oracles",
                   "equilibrium", "runner", "transient", "simulate", "modal", "floquet", "ode_reference", "chaos",
                   "classify_rotor", "sweeps")


#: A relative import of one level, ``from .x import ...`` or ``from . import a, b`` (names in
#: parentheses may run over several lines), at the start of a line.
_RELATIVE_IMPORT = re.compile(r"^[ \t]*from[ \t]+\.(?!\.)(\w*)[\w.]*[ \t]+import[ \t]+(\([^)]*\)|[^\n#]*)", re.M)


def _imports(path: Path) -> set:
    """The top-level rotorlab modules that ``path`` imports (``from .x import``, ``from . import x``),
    read by a scan of its lines: what :func:`_imports_by_ast` finds (the tests check both agree on
    every module), in a hundredth of its time, which every kernel pays once for the cache key."""
    found = set()
    for module, names in _RELATIVE_IMPORT.findall(path.read_text()):
        if module:
            found.add(module)
        else:
            names = re.sub(r"#[^\n]*", "", names).strip("()")
            found.update(n.split(" as ")[0].strip() for n in names.split(",") if n.strip())
    return found


def _imports_by_ast(path: Path) -> set:
    """:func:`_imports` read from the syntax tree: the readable reference."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            if node.module:
                found.add(node.module.split(".")[0])
            else:
                found.update(alias.name for alias in node.names)
    return found


def computing_modules(directory: Path = None) -> list:
    """The file names that :func:`code_fingerprint` covers: the import closure of :data:`COMPUTING_ROOTS`.

    A module no computation imports (the paper's claims, the exercises' checker, a chapter's
    teaching model, the identification's bookkeeping) never changes what a cached sweep holds,
    so adding or editing one keeps the cache; an edit anywhere in the closure clears it.

    Examples
    --------
    >>> names = computing_modules()
    >>> "newmark_fast.py" in names and "bearing.py" in names, "paper.py" in names
    (True, False)
    """
    directory = Path(__file__).parent if directory is None else Path(directory)
    todo, seen = list(COMPUTING_ROOTS), set()
    while todo:
        name = todo.pop()
        path = directory / f"{name}.py"
        if name in seen or not path.is_file():
            continue
        seen.add(name)
        todo.extend(_imports(path) - seen)
    return sorted(f"{name}.py" for name in seen)


def source_fingerprint(names) -> str:
    """SHA-256 of the source files ``names`` of rotorlab (paths below the package folder), names included.

    An entry whose result depends on code outside :func:`computing_modules` (the audit's judging
    code, a table's own module) puts this into its key.

    Examples
    --------
    >>> len(source_fingerprint(["cache.py"])), source_fingerprint(["cache.py"]) == source_fingerprint(["bearing.py"])
    (64, False)
    """
    directory = Path(__file__).parent
    h = hashlib.sha256()
    for name in names:
        h.update(name.encode())
        h.update((directory / name).read_bytes())
    return h.hexdigest()


@functools.lru_cache(maxsize=1)
def code_fingerprint() -> str:
    """SHA-256 of rotorlab's computing modules (:func:`computing_modules`, :func:`source_fingerprint`).

    It leaves out the :mod:`rotorlab.figures` sub-package (figures, tables, widgets) and every
    top-level module that no computation imports, such as :mod:`rotorlab.paper` (the paper's
    claims and the rule comparing finished sweeps with them): none changes what a sweep computes.
    """
    return source_fingerprint(computing_modules())


def _dumps(obj) -> str:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False)


def checksum(record: dict, arrays: dict) -> str:
    """SHA-256 of an entry: its record (without the checksum) and every array's name, dtype, shape and bytes."""
    h = hashlib.sha256(_dumps({k: v for k, v in record.items() if k != "checksum"}).encode())
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(_dumps([name, a.dtype.str, list(a.shape)]).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def _versions() -> dict:
    import numba

    return {"numpy": np.__version__, "numba": numba.__version__}


def _atomic_write(path: Path, write):
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


class Cache:
    """A directory of cache entries for one kind of result (``namespace``).

    Parameters
    ----------
    directory : str or Path, optional
        Root directory (see the module docs for the default).
    namespace : str
        Subdirectory, e.g. ``"bifurcation"``.
    """

    def __init__(self, directory=None, namespace: str = "bifurcation"):
        if not isinstance(namespace, str) or not namespace or "/" in namespace or namespace.startswith("."):
            raise ValueError(f"namespace must be a plain directory name, got {namespace!r}")
        if directory is not None and not isinstance(directory, (str, os.PathLike)):
            raise ValueError(f"directory must be a path (str or Path) or None, got {type(directory).__name__} "
                             f"{directory!r}")
        self.root = Path(directory).expanduser() if directory is not None else default_directory()
        self.namespace = namespace
        self.directory = self.root / namespace
        self._warned_unwritable = False

    def __repr__(self):
        return f"Cache({str(self.root)!r}, namespace={self.namespace!r})"

    def payload(self, inputs: dict) -> dict:
        """What the key hashes: the inputs, the versions of rotorlab, numpy and numba, the code fingerprint."""
        return {"format": FORMAT, "namespace": self.namespace, "version": _version.__version__,
                "code": code_fingerprint(), **_versions(), "inputs": canonical(inputs)}

    def key(self, inputs: dict) -> str:
        """Hex SHA-256 key of ``inputs`` (a dict of everything the entry depends on)."""
        return hashlib.sha256(_dumps(self.payload(inputs)).encode()).hexdigest()

    def path(self, key: str) -> Path:
        """The file of an entry."""
        return self.directory / f"{key}.npz"

    def __contains__(self, key: str) -> bool:
        return self.path(key).is_file()

    def _unwritable(self, exc):
        if not self._warned_unwritable:
            self._warned_unwritable = True
            warnings.warn(f"the cache in {self.directory} cannot be written ({exc}); computing without "
                          "caching", CacheWarning, stacklevel=3)

    def save(self, key: str, arrays: dict, meta: dict = None, inputs: dict = None):
        """Store ``arrays`` (name -> numeric ndarray) and ``meta`` (plain JSON) under ``key``.

        ``inputs``, when given, is stored too and must hash to ``key``. If the cache
        cannot be written, a :class:`CacheWarning` says so (once) and nothing is stored.
        """
        payload = self.payload(inputs) if inputs is not None else None
        if payload is not None and hashlib.sha256(_dumps(payload).encode()).hexdigest() != key:
            raise ValueError("inputs do not hash to key")
        arrays = {str(k): np.asarray(v) for k, v in arrays.items()}
        for k, a in arrays.items():
            if a.dtype == object:
                raise ValueError(f"array {k!r} has dtype object; the cache stores numeric arrays only")
        if RECORD in arrays:
            raise ValueError(f"{RECORD!r} is reserved for the entry's record")
        record = {"format": FORMAT, "key": key, "payload": payload,
                  "arrays": {k: [a.dtype.str, list(a.shape)] for k, a in arrays.items()},
                  "meta": meta if meta is not None else {}}
        record["checksum"] = checksum(record, arrays)
        text = np.frombuffer(_dumps(record).encode(), dtype=np.uint8)
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            _atomic_write(self.path(key), lambda f: np.savez(f, **arrays, **{RECORD: text}))
        except OSError as exc:
            self._unwritable(exc)
            return
        self._remove_stale_tmp()

    def _remove_stale_tmp(self):
        now = time.time()
        try:
            for p in self.directory.glob("*.tmp"):
                try:
                    if now - p.stat().st_mtime > STALE_TMP_SECONDS:
                        p.unlink()
                except OSError:
                    pass
        except OSError:
            pass

    def load(self, key: str):
        """``(arrays, meta)`` of a valid entry, else ``None`` (a bad entry is warned about and deleted)."""
        path = self.path(key)
        if not path.exists():
            return None
        try:
            with np.load(path, allow_pickle=False) as data:
                if RECORD not in data.files:
                    raise ValueError("the entry has no record")
                record = json.loads(bytes(data[RECORD]).decode())
                arrays = {k: np.array(data[k]) for k in data.files if k != RECORD}
            if not isinstance(record, dict) or record.get("format") != FORMAT or record.get("key") != key:
                raise ValueError("format or key does not match")
            if record.get("checksum") != checksum(record, arrays):
                raise ValueError("checksum of the record and arrays does not match")
            payload = record.get("payload")
            if payload is not None and hashlib.sha256(_dumps(payload).encode()).hexdigest() != key:
                raise ValueError("stored inputs do not hash to the key")
            expected = record["arrays"]
            if set(arrays) != set(expected) or any(
                    [arrays[k].dtype.str, list(arrays[k].shape)] != expected[k] for k in arrays):
                raise ValueError("array names, dtypes or shapes do not match the metadata")
            return arrays, record["meta"]
        except FileNotFoundError:             # deleted or replaced by another process meanwhile
            return None
        except Exception as exc:  # noqa: BLE001 - any failure means: recompute
            warnings.warn(f"cache entry {key[:12]} in {self.directory} is unusable ({exc}); recomputing",
                          CacheWarning, stacklevel=2)
            self.delete(key)
            return None

    def delete(self, key: str):
        """Remove an entry (missing files are ignored; an unwritable cache is warned about once)."""
        for p in (self.path(key), self.directory / f"{key}.json"):      # .json: format 1
            try:
                if p.is_dir() and not p.is_symlink():
                    p.rmdir()
                else:
                    p.unlink()
            except FileNotFoundError:
                pass
            except OSError as exc:
                self._unwritable(exc)

    def clear(self) -> int:
        """Remove every entry of this namespace; returns how many were removed."""
        n = 0
        if self.directory.exists():
            for p in self.directory.glob("*.npz"):
                self.delete(p.stem)
                n += 1
            for p in list(self.directory.glob("*.json")) + list(self.directory.glob("*.tmp")):
                try:
                    p.unlink()
                except OSError as exc:
                    self._unwritable(exc)
        return n

    def memo(self, inputs: dict, compute, *, expect: dict = None, meta: bool = False):
        """The arrays ``compute()`` returns for ``inputs``: from the cache on a hit, else computed and stored.

        Parameters
        ----------
        inputs : dict
            Everything the result depends on besides rotorlab's code (which the key covers by
            its fingerprint): pass the computing function and its arguments explicitly.
        compute : callable
            Called with no arguments on a miss; returns a dict of numeric arrays (name ->
            ndarray), or ``(arrays, meta)`` with ``meta`` plain JSON when ``meta=True``.
        expect : dict, optional
            The names of the arrays and their shapes (name -> tuple of ints, ``None`` for a
            length that may be anything; or ``None`` for any shape). A stored entry whose names
            or shapes differ is reported with a :class:`CacheWarning`, deleted and recomputed;
            a computed result that differs is an error of the caller (``ValueError``).
        meta : bool
            Whether ``compute`` returns ``(arrays, meta)``, and so ``memo`` too.

        Returns
        -------
        dict or (dict, dict)
            The arrays (and the metadata), the same on a hit as on the miss that stored them.

        Examples
        --------
        >>> import tempfile, numpy as np
        >>> c = Cache(tempfile.mkdtemp(), namespace="demo")
        >>> calls = []
        >>> def squares(n):
        ...     calls.append(n)
        ...     return {"x": np.arange(n) ** 2}
        >>> c.memo({"f": squares, "n": 4}, lambda: squares(4), expect={"x": (4,)})["x"].tolist()
        [0, 1, 4, 9]
        >>> c.memo({"f": squares, "n": 4}, lambda: squares(4), expect={"x": (4,)})["x"].tolist(), calls
        ([0, 1, 4, 9], [4])
        """
        key = self.key(inputs)
        hit = self.load(key)
        if hit is not None:
            arrays, stored_meta = hit
            problem = _mismatch(arrays, expect)
            if problem is None:
                return (arrays, stored_meta) if meta else arrays
            warnings.warn(f"cache entry {key[:12]} in {self.directory} does not hold what the caller expects "
                          f"({problem}); recomputing", CacheWarning, stacklevel=2)
            self.delete(key)
        result = compute()
        arrays, new_meta = result if meta else (result, None)
        if not isinstance(arrays, dict):
            raise ValueError(f"compute must return a dict of arrays, got {type(arrays).__name__}")
        arrays = {str(k): np.asarray(v) for k, v in arrays.items()}
        problem = _mismatch(arrays, expect)
        if problem is not None:
            raise ValueError(f"the computed arrays do not match expect: {problem}")
        self.save(key, arrays, meta=new_meta, inputs=inputs)
        return (arrays, new_meta if new_meta is not None else {}) if meta else arrays


def _mismatch(arrays: dict, expect: dict):
    """What differs between ``arrays`` and the ``expect`` of :meth:`Cache.memo` (``None``: nothing)."""
    if expect is None:
        return None
    if set(arrays) != set(expect):
        return f"names {sorted(arrays)}, expected {sorted(expect)}"
    for name, shape in expect.items():
        if shape is None:
            continue
        got = tuple(np.shape(arrays[name]))
        if len(got) != len(shape) or any(s is not None and s != g for s, g in zip(shape, got)):
            return f"{name!r} has shape {got}, expected {tuple(shape)}"
    return None


def store_for(cache, namespace: str = "bifurcation"):
    """The :class:`Cache` a ``cache=`` option names: ``True`` (the default directory), a path, a
    :class:`Cache`; ``False`` or ``None`` gives ``None`` (no cache). Anything else is refused.

    Examples
    --------
    >>> store_for(False) is None
    True
    >>> store_for(123)
    Traceback (most recent call last):
    ...
    ValueError: cache must be True, False, a directory (str or Path) or a rotorlab Cache, got int 123
    """
    if isinstance(cache, Cache):
        return cache
    if cache is None or cache is False:
        return None
    if cache is True:
        return Cache(None, namespace=namespace)
    if isinstance(cache, (str, os.PathLike)) and not isinstance(cache, bool):
        return Cache(cache, namespace=namespace)
    raise ValueError(f"cache must be True, False, a directory (str or Path) or a rotorlab Cache, got "
                     f"{type(cache).__name__} {cache!r}")


def cached(namespace: str, inputs: dict, compute, *, expect: dict = None, meta: bool = False, directory=None,
           enabled: bool = True):
    """:meth:`Cache.memo` in the cache ``namespace`` (of ``directory``, default :func:`default_directory`).

    With ``enabled=False`` it only computes (``compute()``), reading and writing nothing.

    Examples
    --------
    >>> import tempfile, numpy as np
    >>> d = tempfile.mkdtemp()
    >>> cached("demo", {"n": 3}, lambda: {"x": np.ones(3)}, expect={"x": (None,)}, directory=d)["x"].tolist()
    [1.0, 1.0, 1.0]
    """
    if not enabled:
        result = compute()
        return (result if isinstance(result, tuple) else (result, {})) if meta else result
    return Cache(directory, namespace=namespace).memo(inputs, compute, expect=expect, meta=meta)
