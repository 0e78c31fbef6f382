"""Each verdict's stability over the numerical settings (issue 26, part 3): the design
(:mod:`.design`: :class:`Variant`, :data:`DESIGN`), the split step's diagram
(:mod:`.split`), the study on the dask path (:mod:`.compute`), the committed file read
back (:mod:`.result`: :func:`table`) and chapter 7's table of judged quantities
(:mod:`.report`).

``make stability`` (``gearmodel stability``) computes the design and writes the
committed ``data/stability.npz``; :func:`table` reads it, refusing a file computed under
other rules or code.
"""

from .design import DESIGN, NotRun, Variant, variant
from .result import COMMITTED, ClaimStability, Study, load, table

__all__ = ["COMMITTED", "ClaimStability", "DESIGN", "NotRun", "Study",
           "Variant", "load", "table", "variant"]
