"""Chapter 9's readings of the regime maps: the maps computed, their rows' onsets, the
settings stated under the figures, the figures' captions, the per-row table, the counts,
the shares above the paper's k_w threshold, the verdicts on claim X1 and conclusion (2)
and the chapter's opening sentences."""

import numpy as np

from ..viz import plotting
from . import analysis, claims, study

#: conclusion (2) of the paper: from this k_w on the system is "always" chaotic
KW_THRESHOLD = 0.32


def regime_maps(quick=False, scheduler=None, n_omega=None, n_transient=None,
                n_points=None):
    """Returns every map of :data:`gearmodel.paper.study.MAPS`, computed or loaded by
    :func:`gearmodel.paper.study.regime_map` at the same resolution.

    Parameters
    ----------
    quick : bool
        The reduced resolution of :func:`gearmodel.paper.study.map_settings`.
    scheduler : str or None
        As for :func:`gearmodel.paper.study.regime_map`.
    n_omega, n_transient, n_points : int or None
        As for :func:`gearmodel.paper.study.map_settings`.

    Returns
    -------
    dict of str to gearmodel.services.maps.RegimeMap
        In the order of :data:`gearmodel.paper.study.MAPS`.
    """
    return {name: study.regime_map(name, quick, scheduler, n_omega=n_omega,
                                   n_transient=n_transient, n_points=n_points)
            for name in study.MAPS}


def onsets(maps, omegas, omega_ref):
    """Returns, per map, its rows' onsets of sustained chaos and first divergences on the
    paper's axis (:func:`gearmodel.paper.analysis.map_onsets`).

    Parameters
    ----------
    maps : dict of str to gearmodel.services.maps.RegimeMap
        The maps by name.
    omegas : ndarray (n,)
        The maps' frequencies w_h* (columns).
    omega_ref : float
        The paper's axis per unit w_h*.

    Returns
    -------
    dict of str to (ndarray (m,), ndarray (m,))
        ``{name: (chaos, divergence)}``, NaN where a row has none.
    """
    return {name: analysis.map_onsets(omegas * omega_ref, m) for name, m in maps.items()}


def settings_text(omegas, s):
    """Returns the sentence on the maps' resolution that the figures' captions end with.

    Parameters
    ----------
    omegas : ndarray (n,)
        The maps' frequencies w_h*.
    s : gearmodel.services.maps.MapSettings
        The maps' sweep settings.

    Returns
    -------
    str
        E.g. "36 frequencies w_h* = 1–3.1; 300 transient periods, 24 section points;
        exponent over 200 periods after 100; chaos when lambda > 0.002".
    """
    return (f"{omegas.size} frequencies w_h* = {omegas[0]:g}–{omegas[-1]:g}; "
            f"{s.n_transient} transient periods, {s.n_points} section points; "
            f"exponent over {s.lyap_periods} periods after {s.lyap_transient}; "
            f"chaos when lambda > {s.chaos_threshold:g}")


#: what each map's figure shows after "Regime (a) and maximal exponent (b) over the
#: paper's axis and", and what its caption adds after the settings
_CAPTIONS = {
    "k_w": ("$k_w$; white triangles: the onset of sustained chaos of each row", " Black: "
            "diverged."),
    "mu0": ("the Coulomb mean friction coefficient $\\mu_0$ (friction switching with the "
            "mesh)", ""),
    "bearing": ("the bearing stiffness ratio (all four bearings)", ""),
}


def caption(name, omegas, s):
    """Returns the caption of the figure of map ``name``, ending with the maps' settings
    (:func:`settings_text`).

    Parameters
    ----------
    name : str
        "k_w", "mu0" or "bearing".
    omegas : ndarray (n,)
        The maps' frequencies w_h*.
    s : gearmodel.services.maps.MapSettings
        The maps' sweep settings.

    Returns
    -------
    str
        MyST Markdown.
    """
    what, tail = _CAPTIONS[name]
    return (f"Regime (a) and maximal exponent (b) over the paper's axis and {what}. "
            f"{settings_text(omegas, s)}.{tail}")


#: the columns of the per-row table
TABLE_HEADER = ("map", "value", "onset of sustained chaos (w)", "first divergence (w)",
                "chaotic share of the row")


def onset_rule_text():
    """Returns the rule of the onset of sustained chaos in words, from the defaults of
    :func:`gearmodel.paper.analysis.chaos_onset` (the rule claim X1 and the maps use).

    Returns
    -------
    str
    """
    import inspect
    params = inspect.signature(analysis.chaos_onset).parameters
    window, share = params["window"].default, params["share"].default
    return (f"the first chaotic frequency from which at least {share:.0%} of the next "
            f"{window} grid frequencies, itself included, are chaotic")


def onsets_table(maps, onsets):
    """Returns the per-row table (:func:`table_rows` under :data:`TABLE_HEADER`) as
    Markdown.

    Parameters
    ----------
    maps : dict of str to gearmodel.services.maps.RegimeMap
        The chapter's maps by name, in the table's order.
    onsets : dict of str to (ndarray (m,), ndarray (m,))
        As for :func:`table_rows`.

    Returns
    -------
    str
        A Markdown (pipe) table.
    """
    return plotting.table(table_rows(maps, onsets), TABLE_HEADER).data


def table_rows(maps, onsets):
    """Returns the rows of the per-row table: (map, value, onset of sustained chaos,
    first divergence, chaotic share), the onsets as text ("none" where a row has none).

    Parameters
    ----------
    maps : dict of str to gearmodel.services.maps.RegimeMap
        The chapter's maps by name, in the table's order.
    onsets : dict of str to (ndarray (m,), ndarray (m,))
        Per map, the rows' onsets of sustained chaos and first divergences on the paper's
        axis (as :func:`onsets` returns them; NaN: none).

    Returns
    -------
    list of tuple of str
    """
    rows = []
    for name, m in maps.items():
        ch, dv = onsets[name]
        for val, c, d, fr in zip(m.values, ch, dv, m.fraction("chaotic")):
            rows.append((name, f"{val:g}", f"{c:.1f}" if np.isfinite(c) else "none",
                         f"{d:.1f}" if np.isfinite(d) else "none", f"{100 * fr:.0f}%"))
    return rows


def kw_shares(kw, threshold=KW_THRESHOLD):
    """Returns (chaotic share, periodic share) of the rows ``k_w >= threshold`` and the
    chaotic share of the rows below, each the mean of the rows' fractions.

    Parameters
    ----------
    kw : gearmodel.services.maps.RegimeMap
        The k_w map.
    threshold : float, optional
        The k_w from which the paper calls the system always chaotic (default
        :data:`KW_THRESHOLD`).

    Returns
    -------
    tuple of float
        ``(chaotic above, periodic above, chaotic below)``, in [0, 1] (NaN without rows).
    """
    hi = kw.values >= threshold - 1e-12
    return (kw.fraction("chaotic")[hi].mean(), kw.fraction("period-1", "period-n")[hi].mean(),
            kw.fraction("chaotic")[~hi].mean())


def summary_text(maps, chaos_kw, threshold=KW_THRESHOLD):
    """Returns the lines the chapter prints under its table: each map's regime counts, the
    shares above ``threshold``, the k_w = 0 row's onset and the onset's range over k_w.

    Parameters
    ----------
    maps : dict of str to gearmodel.services.maps.RegimeMap
        The maps by name (one named "k_w").
    chaos_kw : ndarray (m,)
        The k_w map's onsets of sustained chaos per row (paper's axis; NaN: none).
    threshold : float, optional
        As for :func:`kw_shares`.

    Returns
    -------
    str
        Newline-separated lines.
    """
    lines = [f"{name}: {m.values.size} x {m.omega.size} points; " + ", ".join(
        f"{k} {v}" for k, v in m.counts().items() if v) for name, m in maps.items()]
    chaotic, periodic, _ = kw_shares(maps["k_w"], threshold)
    lines.append(f"k_w >= {threshold:g}: chaotic share {100 * chaotic:.0f}%, "
                 f"periodic share {100 * periodic:.0f}%")
    lines.append(f"k_w = 0 row: onset of sustained chaos at w = "
                 f"{analysis.w_text(chaos_kw[0])} (the paper: 213)")
    finite = np.isfinite(chaos_kw)
    lines.append(f"onset over k_w: min {np.min(chaos_kw[finite]):.1f}, max "
                 f"{np.max(chaos_kw[finite]):.1f}" if finite.any() else
                 f"onset over k_w: {analysis.NONE_FOUND}")
    return "\n".join(lines)


def findings_markdown(maps, onsets, threshold=KW_THRESHOLD):
    """Returns the chapter's Markdown on claim X1 (a safe speed below w = 213), conclusion
    (2) (k_w >= ``threshold`` always chaotic, judged against
    :data:`gearmodel.paper.claims.REPRODUCED`) and the maps' divergences.

    Parameters
    ----------
    maps : dict of str to gearmodel.services.maps.RegimeMap
        The maps "k_w", "mu0" and "bearing".
    onsets : dict of str to (ndarray (m,), ndarray (m,))
        As for :func:`table_rows`.
    threshold : float, optional
        As for :func:`kw_shares`.

    Returns
    -------
    str
    """
    chaos_kw, chaos_mu, chaos_b = (onsets[k][0] for k in ("k_w", "mu0", "bearing"))
    share_hi, per_hi, share_lo = kw_shares(maps["k_w"], threshold)
    verdict = "supports" if share_hi >= claims.REPRODUCED else "does not support"
    return f"""
* **X1 ($\\omega < 213$ is safe).** In the $k_w = 0$ row the onset of sustained chaos is at
  $\\omega$ = {analysis.w_text(chaos_kw[0])} (the finer 1-D sweep of the {{ref}}`scorecard <ch-scorecard>`
  gives the value of claim X1).
  Over the $k_w$ map the onset moves between {np.nanmin(chaos_kw):.1f} and
  {np.nanmax(chaos_kw):.1f}; over the bearing map between {np.nanmin(chaos_b):.1f} and
  {np.nanmax(chaos_b):.1f}; over the friction map between {np.nanmin(chaos_mu):.1f} and
  {np.nanmax(chaos_mu):.1f}. A single speed limit is therefore only as good as the
  parameters it was computed at, and the bearing stiffness, which the paper does not give,
  moves it by {np.nanmax(chaos_b) - np.nanmin(chaos_b):.0f} units of the paper's axis.
* **Conclusion (2) ($k_w \\ge {threshold:g}$ always chaotic).** In the rows $k_w \\ge {threshold:g}$,
  {100 * share_hi:.0f}% of the frequencies are chaotic and {100 * per_hi:.0f}% periodic
  (rows below {threshold:g}: {100 * share_lo:.0f}% chaotic), so
  the model {verdict} "always chaos" above
  the threshold.
* Divergence: {sum(m.counts()['diverged'] for m in maps.values())} of
  {sum(m.code.size for m in maps.values())} map points diverge.
"""


def lead(maps, onsets, threshold=KW_THRESHOLD, limit=213.0):
    """Returns the chapter's opening sentences: where sustained chaos sets in at the
    paper's parameters against the paper's safe limit, how far the unlisted bearing
    stiffness moves it, and whether the k_w map supports "always chaos" above
    ``threshold``; every number computed.

    Parameters
    ----------
    maps : dict of str to gearmodel.services.maps.RegimeMap
        The maps "k_w" (its first row k_w = 0) and "bearing".
    onsets : dict of str to (ndarray (m,), ndarray (m,))
        As for :func:`table_rows`.
    threshold : float, optional
        As for :func:`kw_shares`.
    limit : float, optional
        The paper's safe operating limit on its axis (claim X1, default 213).

    Returns
    -------
    str
        Two or three sentences of MyST Markdown.
    """
    first = onsets["k_w"][0][0]
    if np.isfinite(first):
        side = "below" if first < limit else "at or above"
        out = [f"At the paper's parameters sustained chaos sets in at $\\omega$ = "
               f"{first:.1f}, {side} the paper's safe limit of {limit:g}."]
    else:
        out = [f"At the paper's parameters the map finds no onset of sustained chaos, "
               f"below or above the paper's safe limit of {limit:g}."]
    chaos_b = onsets["bearing"][0]
    if np.isfinite(chaos_b).any():
        out.append(f"The bearing stiffness, which the paper does not give, moves that onset "
                   f"between {np.nanmin(chaos_b):.1f} and {np.nanmax(chaos_b):.1f}.")
    share_hi, _, share_lo = kw_shares(maps["k_w"], threshold)
    verdict = "support" if share_hi >= claims.REPRODUCED else "do not support"
    out.append(f"Above $k_w = {threshold:g}$ {100 * share_hi:.0f}% of the frequencies are "
               f"chaotic ({100 * share_lo:.0f}% below it): the maps {verdict} the paper's "
               f"\"always chaos\" there.")
    return " ".join(out)
