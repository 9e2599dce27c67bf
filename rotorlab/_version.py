"""The package's version, in a module of its own so that any module may read it without importing
the package's face (``rotorlab/__init__.py``, the top layer)."""

#: The version of rotorlab (as in pyproject.toml); part of every cache key.
__version__ = "0.1.0"
