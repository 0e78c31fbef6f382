"""Computes into the results cache ($GEARMODEL_CACHE), before the chapters are executed two
at a time, the one result every chapter reads first: the book's frequency axis, the
located fold where the period-4 orbit is born (:func:`gearmodel.paper.study.omega_ref`).

    python tools/warm_results.py

Why: on an empty cache the first two chapters (make nbval, make book) each located the
fold, the same continuation at the same time. Located once here, every chapter reads it
from the cache. This is the chapters' own call; nothing is computed differently.
"""

import time


def main():
    from gearmodel.paper import study
    t = time.perf_counter()
    ref = study.omega_ref(False)
    print(f"the book's axis, omega_ref = {ref:.4f}, in the results cache: "
          f"{time.perf_counter() - t:.0f} s")


if __name__ == "__main__":
    main()
