"""The command line's figures of a sweep, one per PNG: a bifurcation diagram, an exponent
curve with its chaos threshold, and a regime map over two parameters with its exponents.

matplotlib is imported when a figure is drawn, not with the module: the command line
imports this module for every command, ``--help`` and bad input included.
"""


def bifurcation_figure(b, p, title):
    """Returns the PNG's figure of a Bifurcation ``b`` of parameters ``p``.

    Parameters
    ----------
    b : gearmodel.Bifurcation
        The diagram.
    p : GearParams
        Its parameters (``omega_ref`` gives the paper's axis).
    title : str
        The title (what was changed from the paper's values).

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    from . import plotting
    fig, ax = plt.subplots()
    plotting.bifurcation(ax, b, p.omega_ref, title=title)
    return fig


def lyapunov_figure(c, p, title, threshold):
    """Returns the PNG's figure of a LyapunovCurve ``c``, with the chaos threshold line.

    Parameters
    ----------
    c : gearmodel.LyapunovCurve
        The exponents.
    p : GearParams
        Their parameters.
    title : str
        The title.
    threshold : float
        The chaos threshold drawn as a dashed line.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    from . import plotting
    fig, ax = plt.subplots()
    plotting.lyapunov(ax, c, p.omega_ref, title=title, threshold=threshold)
    return fig


def map_figure(m, p, axis, title):
    """Returns the PNG's figure of a RegimeMap ``m``: (a) the regimes, (b) the exponents.

    Parameters
    ----------
    m : gearmodel.services.maps.RegimeMap
        The map.
    p : GearParams
        Its base parameters.
    axis : str
        The map's second parameter (the y label).
    title : str
        The title of panel (a).

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    from . import plotting
    fig, (a, b) = plt.subplots(2, 1, figsize=(7.5, 7.4))
    plotting.regime_map(a, m, p.omega_ref, axis, title=f"(a) regime; {title}")
    mesh = plotting.exponent_map(b, m, p.omega_ref, axis,
                                 title="(b) maximal Lyapunov exponent (black: diverged)",
                                 top_axis=False)
    fig.colorbar(mesh, ax=b, label=r"$\lambda_{max}$")
    return fig
