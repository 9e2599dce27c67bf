"""rotorlab.figures.glue writes the same output as MyST-NB's glue, which the book's {glue} roles read."""
import IPython.display
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pytest

import myst_nb.ext.glue as myst_glue
from rotorlab.figures.glue import GLUE_PREFIX, glue


def _calls(monkeypatch, function, *args):
    seen = []
    fake = lambda obj, **kw: seen.append((obj, kw))
    monkeypatch.setattr(myst_glue, "ipy_display", fake)
    monkeypatch.setattr(IPython.display, "display", fake)
    function(*args)
    return seen


@pytest.mark.parametrize("display", [False, True])
def test_the_same_display_as_myst_nb(monkeypatch, display):
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], [1, 0])
    for value in (203.4, np.float64(1e-7), 12, "forward", fig):
        ours = _calls(monkeypatch, glue, "x", value, display)
        theirs = _calls(monkeypatch, myst_glue.glue, "x", value, display)
        assert ours == theirs and len(ours) == 1
        data, kw = ours[0]
        assert kw["raw"] is True and kw["metadata"]["scrapbook"] == {"name": "x",
                                                                     "mime_prefix": "" if display else GLUE_PREFIX}
        assert all(k.startswith("" if display else GLUE_PREFIX) for k in data)
    plt.close(fig)
    assert myst_glue.GLUE_PREFIX == GLUE_PREFIX


@pytest.mark.parametrize("args, word", [(("", 1.0), "name"), ((None, 1.0), "name"), (("x", 1.0, "no"), "display")])
def test_bad_input(args, word):
    with pytest.raises(ValueError, match=word):
        glue(*args)
