"""The paper's frequency axis versus the model's dimensionless mesh frequency w_h*.

The paper plots every diagram against an "w" of about 100-280 without saying how it relates
to w_h* (model note 23; its own unit conversions disagree with each other). The model
computes in w_h*; the book shows the paper's axis through one explicit linear map
``w_paper = omega_ref * w_h*``, ``omega_ref`` a field of :class:`GearParams`, fitted in the
book to the paper's first transition (period-1 to period-n at w = 163.3) and shown there.
"""

from ..dynamics import checks as v

#: the paper's first transition (period-1 -> 4 points), used to fit omega_ref
PAPER_FIRST_TRANSITION = 163.3


def fit_omega_ref(omega_h_transition, paper_value=PAPER_FIRST_TRANSITION):
    """Returns omega_ref, mapping ``omega_h_transition`` onto the paper's ``paper_value``.

    Parameters
    ----------
    omega_h_transition : float
        The model's first transition (period-1 to period-n), in w_h*; finite and > 0.
    paper_value : float, optional
        The paper's value of that transition (default :data:`PAPER_FIRST_TRANSITION`,
        163.3); finite and > 0.

    Returns
    -------
    float
        ``paper_value / omega_h_transition``.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If an argument is not finite and > 0.
    """
    return v.positive("paper_value", paper_value) / v.positive("omega_h_transition",
                                                                omega_h_transition)
