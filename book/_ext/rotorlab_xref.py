"""Sphinx extension: resolve references to rotorlab's objects by the names docstrings use.

The package re-exports its main classes and functions at the top level
(``rotorlab.paper_rotor``, ``rotorlab.Rotor.with_parameter``), while the API page
documents each one once, in the module that defines it
(``rotorlab.presets.paper_rotor``). Docstrings also name classes of a sibling
module without its module path (``State`` in :mod:`rotorlab.simulate`). This
handler sends such a reference on to the documented definition: a public alias
by importing it, a bare name when exactly one documented rotorlab object ends
with it. Anything else stays unresolved, so a misspelt name is still reported.
"""
from __future__ import annotations

import importlib


def _canonical_name(target: str):
    """``"rotorlab.Rotor.with_parameter"`` -> ``"rotorlab.assembly.Rotor.with_parameter"``."""
    if not target.startswith("rotorlab."):
        return None
    parts = target.split(".")
    obj = importlib.import_module("rotorlab")
    try:
        for name in parts[1:]:
            obj = getattr(obj, name)
    except AttributeError:
        return None
    # a method or attribute of a re-exported class: use the class's canonical path
    head = getattr(importlib.import_module("rotorlab"), parts[1], None)
    module = getattr(head, "__module__", None)
    qualname = getattr(head, "__qualname__", None)
    if not module or not qualname:
        return None
    canonical = ".".join([module, qualname] + parts[2:])
    return None if canonical == target else canonical


def _unique_suffix(domain, target: str):
    """The one documented ``rotorlab.*`` object whose name ends with ``.target``."""
    suffix = "." + target
    found = [name for name in domain.objects if name.startswith("rotorlab.") and name.endswith(suffix)]
    return found[0] if len(found) == 1 else None


def _missing_reference(app, env, node, contnode):
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "")
    domain = env.get_domain("py")
    canonical = _canonical_name(target) or _unique_suffix(domain, target)
    if canonical is None:
        return None
    return domain.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], canonical, node, contnode)


def setup(app):
    app.connect("missing-reference", _missing_reference)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
