"""Every example in rotorlab's docstrings runs and prints what it says (the API page shows them)."""
from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest

import rotorlab

MODULES = sorted(m.name for m in pkgutil.iter_modules(rotorlab.__path__))


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name, capsys):
    module = importlib.import_module(f"rotorlab.{name}")
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    report = capsys.readouterr().out
    assert result.failed == 0, report
