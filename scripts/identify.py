"""make identify: fit the settings the paper did not state on its own claims, and write
book/data/identification.json (see rotorlab.identification.plan; one core, through the cache)."""
import sys
import time
from pathlib import Path

from rotorlab import identification

OUT = Path(__file__).resolve().parents[1] / "book" / "data" / "identification.json"

if __name__ == "__main__":
    tic = time.time()
    identification.plan(OUT, n_jobs=1, log=lambda s: print(f"[{time.time() - tic:7.0f} s] {s}", flush=True))
    print(f"wrote {OUT} in {time.time() - tic:.0f} s", file=sys.stderr)
