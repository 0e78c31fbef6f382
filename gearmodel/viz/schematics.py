"""Redrawn schematics of the paper's figures 4 (the 6-DOF model) and 5 (spread angles)."""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Circle, FancyArrowPatch, Rectangle


def _spring(ax, p0, p1, n=6, w=0.06, **kw):
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    d = p1 - p0
    L = np.hypot(*d)
    u, nrm = d / L, np.array([-d[1], d[0]]) / L
    s = np.linspace(0, 1, 2 * n + 3)
    off = np.zeros_like(s)
    off[2:-2] = w * np.where(np.arange(2 * n - 1) % 2 == 0, 1, -1)
    pts = p0[None, :] + s[:, None] * d[None, :] + off[:, None] * nrm[None, :]
    ax.plot(pts[:, 0], pts[:, 1], "k-", lw=0.9, **kw)


def _ground(ax, x, y, horizontal=True):
    if horizontal:
        ax.plot([x - 0.15, x + 0.15], [y, y], "k-", lw=1.5)
        for k in np.linspace(-0.15, 0.12, 6):
            ax.plot([x + k, x + k + 0.04], [y, y - 0.05], "k-", lw=0.6)
    else:
        ax.plot([x, x], [y - 0.15, y + 0.15], "k-", lw=1.5)
        for k in np.linspace(-0.15, 0.12, 6):
            ax.plot([x, x - 0.05], [y + k, y + k + 0.04], "k-", lw=0.6)


def figure4():
    """Returns a figure: two gears on bearings (k, c, backlash in x and y), joined by the
    mesh spring k_h(t), damper c_h and backlash b, with the excitations.

    Returns
    -------
    matplotlib.figure.Figure
        One axes, drawn without data.
    """
    fig, ax = plt.subplots(figsize=(7.5, 4.0))
    for cx, name, sub in ((-1.0, "pinion p", "p"), (1.0, "gear g", "g")):
        ax.add_patch(Circle((cx, 0), 0.55, fill=False, lw=1.5))
        ax.add_patch(Circle((cx, 0), 0.06, color="k"))
        ax.text(cx, 0.68, f"{name}\n$m_{sub}, J_{sub}, R_{sub}$", ha="center", fontsize=9)
        _spring(ax, (cx, -0.55), (cx, -1.15))
        _ground(ax, cx, -1.15)
        ax.text(cx + 0.08, -0.9, f"$k_{{{sub}y}}, c_{{{sub}y}}, b$", fontsize=9)
        side = -1 if sub == "p" else 1
        _spring(ax, (cx + side * 0.55, 0.0), (cx + side * 1.1, 0.0))
        _ground(ax, cx + side * 1.1, 0.0, horizontal=False)
        ax.text(cx + side * 0.85, 0.1, f"$k_{{{sub}x}}, c_{{{sub}x}}$", fontsize=9,
                ha="center")
        ax.add_patch(FancyArrowPatch((cx, 0), (cx + 0.3, 0.3), arrowstyle="->",
                                     mutation_scale=8, color="tab:red"))
        ax.text(cx + 0.3, 0.32, f"$F_{{e{1 if sub == 'p' else 2}}}$", color="tab:red",
                fontsize=9)
    _spring(ax, (-0.45, 0.12), (0.45, 0.12), n=5, w=0.05)
    ax.add_patch(Rectangle((-0.2, -0.22), 0.4, 0.14, fill=False))
    ax.plot([-0.45, -0.2], [-0.15, -0.15], "k-", lw=0.9)
    ax.plot([0.2, 0.45], [-0.15, -0.15], "k-", lw=0.9)
    ax.text(0, 0.22, "$k_h(t)$ with $k_w$, backlash $b$", ha="center", fontsize=9)
    ax.text(0, -0.36, "$c_h$; $e(t)$, friction $\\mu(t)W$", ha="center", fontsize=9)
    ax.annotate("", xy=(-1.0, 1.25), xytext=(-1.0, 0.95),
                arrowprops=dict(arrowstyle="->"))
    ax.text(-0.95, 1.1, "$y$", fontsize=9)
    ax.annotate("", xy=(-2.45, -1.3), xytext=(-2.15, -1.3),
                arrowprops=dict(arrowstyle="<-"))
    ax.text(-2.15, -1.25, "$x$", fontsize=9)
    ax.text(-2.5, 1.2, "$T_p$ drives p;  $T_g$ loads g", fontsize=9)
    ax.set_xlim(-2.6, 2.6)
    ax.set_ylim(-1.45, 1.45)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig


def figure5(alpha=(0.324, 0.453, 0.413, 0.717, 0.845)):
    """Returns a figure: the spread angles alpha_A ... alpha_E of the driving gear (rad),
    with the friction reversing at the pitch point C.

    Parameters
    ----------
    alpha : tuple of 5 float
        alpha_A, alpha_B, alpha_C, alpha_D, alpha_E in radians (default: the paper's).

    Returns
    -------
    matplotlib.figure.Figure
        One axes.
    """
    aA, aB, aC, aD, aE = alpha
    fig, ax = plt.subplots(figsize=(5.0, 4.0))
    th = np.linspace(0, 1.0, 200)
    ax.plot(np.cos(th), np.sin(th), "k-", lw=0.8)
    for name, a in (("A", aA), ("B", aB), ("C", aC), ("D", aD), ("E", aE)):
        ax.plot([0, 1.15 * np.cos(a)], [0, 1.15 * np.sin(a)],
                "-", lw=1.4 if name == "C" else 0.8, color="tab:red" if name == "C" else "k")
        ax.text(1.2 * np.cos(a), 1.2 * np.sin(a), f"$\\alpha_{name}$ = {a:.3f}", fontsize=9)
    ax.text(0.05, -0.1, "driving gear centre", fontsize=9)
    ax.text(0.15, 0.95, "friction > 0 from A to C,\n< 0 from C to D (eq. 6)", fontsize=9)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig
