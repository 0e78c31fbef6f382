"""Synthetic inputs of the drawing functions (no integration): a period-1 branch, its
transitions, a brute-force diagram, a scenario, regime maps, spectra, sections."""

from types import SimpleNamespace

import numpy as np

from gearmodel.dynamics import Regime

REF = 100.0
KINDS = ("fold", "grazing", "neimark-sacker", "period-doubling", "grazing", "fold")
SHORT = {"fold": "F", "grazing": "G", "neimark-sacker": "NS", "period-doubling": "PD"}


def bif(n=41, lo=1.4, hi=1.9):
    w = np.linspace(lo, hi, n)
    pts = np.zeros((n, 5, 10))
    pts[:, :, 9] = 4.2218e-3 + 1e-8 * np.arange(5)[None, :] + 0.01 * w[:, None]
    return SimpleNamespace(omega=w, points=pts, diverged=np.zeros(n, bool),
                           status=["ok"] * n)


def branch(n=30, lo=1.4, hi=1.9):
    v = np.linspace(lo, hi, n)
    x = np.zeros((n, 10))
    x[:, 9] = 4.2218e-3 + 0.01 * v
    return SimpleNamespace(k=1, values=v, x=x, stable=v < 1.7, events=[])


def crowded_rows(centre=1.65, spread=0.01 * 0.5, n=6):
    """n transitions within ``spread`` (in w_h*) around ``centre``: 1 % of a 0.5 axis."""
    rows = []
    for i, w in enumerate(np.linspace(centre - spread / 2, centre + spread / 2, n), 1):
        kind = KINDS[(i - 1) % len(KINDS)]
        x = np.zeros(10)
        x[9] = 4.2218e-3 + 0.01 * w
        rows.append(dict(kind=kind, label=f"{SHORT[kind]}{i}", paper=w * REF,
                         event=SimpleNamespace(x=x, value=w, kind=kind)))
    return rows


def scenario():
    sweep = bif(21)
    return SimpleNamespace(branch=branch(), extra=(), up=sweep, down=sweep, params=None)


def diagram(n=41):
    b = bif(n)
    lam = np.linspace(-0.02, 0.01, n)
    regimes = [Regime("period-1", 1, 1) if x < 0 else Regime("chaotic", 0, 5) for x in lam]
    return SimpleNamespace(bif=b, curve=SimpleNamespace(omega=b.omega, lam=lam),
                           regimes=regimes)


def spectra():
    f = np.linspace(0, 3, 301)
    return {"f_perturbed": f, "psd_perturbed": 1e-6 + np.exp(-f),
            "f_clean": f, "psd_clean": 1e-9 + np.exp(-2 * f)}


def section(n=100):
    s = np.zeros((n, 10))
    s[:, 8] = 4.2218e-3 + 1e-8 * np.sin(np.arange(n))
    s[:, 9] = -0.1 + 1e-8 * np.cos(np.arange(n))
    return s
