"""``import rotorlab`` freezes the garbage collector's objects at exit (``rotorlab/__init__.py``), so
that a kernel that used rotorlab exits without several full collections over its objects.

The oracle is the documented behaviour of ``gc.freeze``: cyclic garbage left at exit is finalised
by the exit's collections without the freeze and not with it.
"""
from __future__ import annotations

import subprocess
import sys

import pytest

CYCLE = """
class Noisy:
    def __del__(self):
        print("finalised", flush=True)
a = Noisy(); b = Noisy(); a.other = b; b.other = a   # a cycle: only the collector frees it
del a, b
"""


@pytest.mark.parametrize("with_rotorlab", [False, True])
def test_cyclic_garbage_at_exit_is_left_to_the_os_only_with_rotorlab(with_rotorlab):
    code = ("import gc; gc.disable()\n"            # the cycle must survive until exit
            + ("import rotorlab\n" if with_rotorlab else "") + CYCLE)
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert ("finalised" in done.stdout) is (not with_rotorlab)


def test_the_freeze_leaves_collection_working_until_exit():
    """The handler runs at exit only: in a running process the collector still frees cycles."""
    code = ("import gc, rotorlab\n" + CYCLE + "print('collected', gc.collect() > 0, flush=True)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[:3] == ["finalised", "finalised", "collected True"]
