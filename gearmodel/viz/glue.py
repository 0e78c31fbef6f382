"""Figures, captions and tables handed to the book by name (myst-nb's ``glue``), so that
the page places each one in a numbered ``{glue:figure}`` or ``{table}`` with its caption
under it, referable by its label.

A chapter's code cell computes and glues; a Markdown cell after it places the result::

    glue.figure("fig-paper-6", fig, caption)        # in a code cell tagged remove-output

    ```{glue:figure} fig-paper-6
    :name: fig-paper-6
    :alt: Bifurcation diagram of x10 against the mesh frequency

    {glue:md}`fig-paper-6-caption:myst`
    ```

The caption is computed from the run's parameters, like every printed number; the
Markdown cell holds only the label and the alternative text.
"""

CAPTION_SUFFIX = "-caption"


def _glue(name, value):
    from myst_nb import glue        # the book's toolchain, not a dependency of the package
    glue(name, value, display=False)


def caption_key(name):
    """Returns the glue key of the caption of figure ``name``.

    Parameters
    ----------
    name : str
        The figure's glue key (and label), e.g. "fig-paper-6".

    Returns
    -------
    str
        ``name + "-caption"``.
    """
    return name + CAPTION_SUFFIX


def figure(name, fig, caption):
    """Returns None; glues ``fig`` under ``name`` and its Markdown ``caption`` under
    :func:`caption_key`, then closes ``fig`` (so the notebook does not show it a second
    time where the code cell runs).

    Parameters
    ----------
    name : str
        The glue key and the figure's label, e.g. "fig-paper-6" (letters, digits and
        hyphens: a colon would end the key in ``{glue:md}`key:myst```).
    fig : matplotlib.figure.Figure
        The figure.
    caption : str
        Its caption, MyST Markdown (maths in ``$...$``).

    Raises
    ------
    ValueError
        If ``name`` holds a character other than letters, digits, "-" and "_".
    """
    import matplotlib.pyplot as plt
    from IPython.display import Markdown
    _check(name)
    _glue(name, fig)
    _glue(caption_key(name), Markdown(caption))
    plt.close(fig)


def table(name, markdown):
    """Returns None; glues the Markdown table ``markdown`` under ``name``, for a
    ``{table}`` directive whose body is ``{glue:md}`` of it.

    Parameters
    ----------
    name : str
        The glue key, e.g. "tab-baseline-regimes".
    markdown : str
        A Markdown (pipe) table.

    Raises
    ------
    ValueError
        If ``name`` holds a character other than letters, digits, "-" and "_".
    """
    from IPython.display import Markdown
    _check(name)
    _glue(name, Markdown(markdown))


def text(name, value):
    """Returns None; glues ``value`` as Markdown under ``name`` (a sentence or a number
    the page's prose quotes with ``{glue:md}`name:myst```).

    Parameters
    ----------
    name : str
        The glue key.
    value : object
        Shown as ``str(value)``, parsed as MyST Markdown.

    Raises
    ------
    ValueError
        If ``name`` holds a character other than letters, digits, "-" and "_".
    """
    from IPython.display import Markdown
    _check(name)
    _glue(name, Markdown(str(value)))


def _check(name):
    if not name or not all(c.isalnum() or c in "-_" for c in name):
        raise ValueError(f"name must hold only letters, digits, '-' and '_', got {name!r}")
