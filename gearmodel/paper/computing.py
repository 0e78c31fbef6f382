"""What the appendix "How this book is computed" tabulates: the provenance of the committed
search over the paper's readings, read from the search file's own metadata (the code and
rules versions that produced it, the run that wrote it, how many readings that run
computed and how many it read from the results cache), so that the page states what the
file says rather than a typed copy of it.
"""

#: the columns of :func:`provenance_markdown`
PROVENANCE_HEADER = ("what", "value")


def provenance_rows(meta, sections=None):
    """Returns the rows of the search's provenance table, from its metadata.

    Parameters
    ----------
    meta : dict
        The ``meta`` of a :class:`gearmodel.paper.readings.SearchResult`: ``code`` and
        ``rules`` (the versions, hashes of the sources), ``seed``, ``n`` (readings drawn
        besides the default), ``n_full`` (readings judged on every searched section),
        ``grid`` (a dict with ``n_omega``, ``w_min`` and ``w_max``), ``seconds`` (wall
        time of the run that wrote the file), ``readings_computed`` and
        ``readings_cached``.
    sections : dict, optional
        ``{section: claim ids}`` of the searched sections, the one every reading is judged
        on first (:data:`gearmodel.paper.readings.SECTIONS`); default None: the claims
        are not counted.

    Returns
    -------
    list of tuple of str
        ``(what, value)`` pairs, in the order the appendix shows them; the run time in
        minutes, rounded to the minute.
    """
    grid = meta["grid"]
    full = f"the default and the first {meta['n_full']}"
    if sections:
        first, *_ = sections
        n_all = sum(len(ids) for ids in sections.values())
        full += (f": all {n_all} claims of sections {', '.join(sections)} (the others: "
                 f"section {first}'s {len(sections[first])})")
    computed, cached = int(meta["readings_computed"]), int(meta["readings_cached"])
    return [
        ("code version (hash of the computational sources)", f"`{meta['code']}`"),
        ("rules version (hash of the judges and their thresholds)", f"`{meta['rules']}`"),
        ("seed of the Sobol design", str(meta["seed"])),
        ("readings", f"{int(meta['n']) + 1} (the book's default and {meta['n']} drawn)"),
        ("judged on every searched section", full),
        ("frequencies per diagram", f"{grid['n_omega']}, $\\omega_h^*$ in "
                                    f"[{grid['w_min']:g}, {grid['w_max']:g}]"),
        ("wall time of the run that wrote the file", f"{meta['seconds'] / 60:.0f} min"),
        ("readings computed by that run", str(computed)),
        ("readings read from the results cache", str(cached)),
        ("readings in the file", str(computed + cached)),
    ]


def provenance_markdown(meta, sections=None):
    """Returns the provenance table of :func:`provenance_rows` as a Markdown pipe table.

    Parameters
    ----------
    meta : dict
        As for :func:`provenance_rows`.
    sections : dict, optional
        As for :func:`provenance_rows`.

    Returns
    -------
    str
        A header row of :data:`PROVENANCE_HEADER`, a rule, then one line per row.
    """
    lines = ["| " + " | ".join(PROVENANCE_HEADER) + " |",
             "|" + "---|" * len(PROVENANCE_HEADER)]
    lines += [f"| {what} | {value} |" for what, value in provenance_rows(meta, sections)]
    return "\n".join(lines)
