"""The settings of a pseudo-arclength continuation as one value,
:class:`ContinuationSettings` (step control, corrector and event tolerances), validated
once when it is made and passed unchanged through every layer
(:func:`gearmodel.dynamics.continuation`, :func:`gearmodel.orbits.continuation`,
:func:`gearmodel.services.cache.continuation`), as BifurcationKit's ``ContinuationPar``
is, instead of the same keywords repeated in each."""

import dataclasses
from dataclasses import dataclass

from . import checks as a


@dataclass(frozen=True)
class ContinuationSettings:
    """The step control and tolerances of a continuation (:func:`continuation`), frozen and
    validated: a field out of its range raises ``ValueError`` naming it and the range.

    ``ds``, ``ds_min``, ``ds_max``: floats > 0, the initial, smallest and largest
    arclength step (defaults 0.01, 1e-6, 0.1; ds_min <= ds <= ds_max); ``max_points``: int
    >= 2, the most branch points (default 1000); ``tol``: float > 0, the Newton tolerance
    |G|_inf <= tol * (1 + |x|_inf) (default 1e-10); ``max_iter``: int >= 1, Newton steps
    per corrector (default 8); ``event_tol``: float > 0, the location tolerance of events
    in arclength (default 1e-8); ``jump_tol``: float > 0, the largest residual of a
    located event (default 1e-3; a double multiplier at -1, as at Mathieu's tongue edges,
    has a residual of about sqrt(event_tol)).

    >>> s = ContinuationSettings(ds=0.05, ds_max=0.2)
    >>> s.replace(event_tol=1e-10).event_tol
    1e-10
    """
    ds: float = 0.01
    ds_min: float = 1e-6
    ds_max: float = 0.1
    max_points: int = 1000
    tol: float = 1e-10
    max_iter: int = 8
    event_tol: float = 1e-8
    jump_tol: float = 1e-3

    def __post_init__(self):
        # each field is stored as its check returns it (a float or an int)
        checked = dict(ds_min=a.positive("ds_min", self.ds_min),
                       ds_max=a.positive("ds_max", self.ds_max),
                       ds=a.positive("ds", self.ds))
        if not checked["ds_min"] <= checked["ds"] <= checked["ds_max"]:
            raise ValueError(f"ds must lie in [ds_min, ds_max] = [{checked['ds_min']!r}, "
                             f"{checked['ds_max']!r}], got {checked['ds']!r}")
        checked.update(max_points=a.integer("max_points", self.max_points, 2),
                       tol=a.positive("tol", self.tol),
                       max_iter=a.integer("max_iter", self.max_iter, 1),
                       event_tol=a.positive("event_tol", self.event_tol),
                       jump_tol=a.positive("jump_tol", self.jump_tol))
        for name, value in checked.items():
            object.__setattr__(self, name, value)

    def replace(self, **changes):
        """Returns a copy of these settings with ``changes`` applied, validated again.

        Parameters
        ----------
        **changes
            New values of fields, by name (e.g. ``ds=0.05``).

        Returns
        -------
        ContinuationSettings

        Raises
        ------
        TypeError
            If a name is not a field.
        ValueError
            If a new value is out of its range.
        """
        return dataclasses.replace(self, **changes)


def check_settings(settings):
    """Returns ``settings`` if it is a :class:`ContinuationSettings`, else raises.

    Parameters
    ----------
    settings : ContinuationSettings
        The value to check.

    Returns
    -------
    ContinuationSettings

    Raises
    ------
    TypeError
        If ``settings`` is not a :class:`ContinuationSettings`.
    """
    if not isinstance(settings, ContinuationSettings):
        raise TypeError(f"settings must be a ContinuationSettings, got "
                        f"{type(settings).__name__} {settings!r}")
    return settings
