"""What the claims are judged on: :class:`Inputs`, the diagrams of the study's cases on
the fitted frequency axis and the section-3.4 measurements, each computed (or loaded)
once."""

from .. import axis, study


class Inputs:
    """What the claims are judged on: the diagrams of the study's cases on the axis of the
    fitted omega_ref, and the section-3.4 measurements, each computed (or loaded) once.

    Parameters
    ----------
    quick : bool
        The book's reduced resolution.
    """

    def __init__(self, quick):
        self.quick = quick
        self._settings = {"main": study.settings(quick), "tpass": study.settings(quick, "tpass")}
        # the axis from the located fold where the period-4 orbit is born (NaN, and said
        # by claim B1, when none is found: no default scale)
        self.axis_fit = axis.located(study.case_params("baseline"), quick, lambda: study.diagram(
            "baseline", self._settings["main"]))
        self.ref = self.axis_fit.value
        self._diagrams = {}
        # the section-3.4 results, computed once: the robustness table judges every
        # claim again at every combination of thresholds, and recomputing claim R1's
        # direct-path section pairs each time would dominate a chapter
        self._memo = {}

    def _once(self, key, compute):
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    def diagram(self, case, kind="main"):
        """Returns the :class:`gearmodel.paper.study.Diagram` of ``case`` on the fitted axis.

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.study.CASES`.
        kind : {"main", "tpass"}
            The sweep settings (:func:`gearmodel.paper.study.settings`).

        Returns
        -------
        gearmodel.paper.study.Diagram
        """
        key = (case, kind)
        if key not in self._diagrams:
            self._diagrams[key] = study.diagram(case, self._settings[kind],
                                                omega_ref=self.ref)
        return self._diagrams[key]

    def compare_sections(self):
        """Returns :func:`gearmodel.paper.perturbation.compare_sections` (claim R1).

        Returns
        -------
        list of dict
        """
        from .. import perturbation as ps
        return self._once("compare_sections", lambda: ps.compare_sections(self.quick, self.ref))

    def spectra(self):
        """Returns :func:`gearmodel.paper.perturbation.spectra` (claim R2).

        Returns
        -------
        dict
        """
        from .. import perturbation as ps
        return self._once("spectra", lambda: ps.spectra(self.quick, self.ref))

    def structure(self, case):
        """Returns :func:`gearmodel.paper.perturbation.structure` of ``case`` (R3).

        Parameters
        ----------
        case : str
            A perturbed case of :data:`gearmodel.paper.study.CASES`.

        Returns
        -------
        float
        """
        from .. import perturbation as ps
        return self._once(("structure", case), lambda: ps.structure(self.quick, case))

    def torus_check(self, case, kind="main"):
        """Returns the :class:`gearmodel.paper.tori.TorusCheck` of the diagram of ``case``
        (the second check of its "quasi-periodic" frequencies, computed once).

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.study.CASES`.
        kind : {"main", "tpass"}
            The sweep settings, as for :meth:`diagram`.

        Returns
        -------
        gearmodel.paper.tori.TorusCheck
        """
        from .. import tori

        def compute():
            d, s = self.diagram(case, kind), self._settings[kind]
            p = study.case_params(case)
            return tori.check(d, p, s, study.step(case, s, p),
                              seed=s.seed if p.perturbed else None)
        return self._once(("torus_check", case, kind), compute)
