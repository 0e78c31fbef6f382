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
    variant : gearmodel.paper.stability.design.Variant, optional
        Numerical settings changing every diagram served (grid, transients, section
        points, step or scheme, initial state; its ``diagram`` method computes them);
        default None, the book's. The section-3.4 measurements run under the variants
        of the transient, the section points and the step, and the sections and spectra
        (R1, R2) also under those of the initial state; under the others (the grid, the
        split scheme, which takes no perturbed model, and R3's noisy diagrams from other
        initial states, left out for their cost) they raise
        :class:`gearmodel.paper.stability.design.NotRun` (the variant's ``not_run``).
    """

    def __init__(self, quick, variant=None):
        self.quick = quick
        self.variant = None if variant is None or variant.is_book else variant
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
            if self.variant is None:
                self._diagrams[key] = study.diagram(case, self._settings[kind],
                                                    omega_ref=self.ref)
            else:
                self._diagrams[key] = self.variant.diagram(case, self._settings[kind],
                                                           self.ref)
        return self._diagrams[key]

    def sweep(self, case, kind="main"):
        """Returns ``(settings, h_max)``: the sweep settings and the step bound that
        :meth:`diagram` runs ``case`` with (the variant's, if any), for a second check on
        the same diagram (e.g. a torus check).

        Parameters
        ----------
        case : str
            A key of :data:`gearmodel.paper.study.CASES`.
        kind : {"main", "tpass"}
            The sweep settings (:func:`gearmodel.paper.study.settings`).

        Returns
        -------
        (gearmodel.paper.cases.Settings, float)
        """
        s = self._settings[kind]
        if self.variant is None:
            return s, study.step(case, s)
        sv = self.variant.settings(s)
        return sv, study.step(case, sv) / self.variant.step

    def _numerics(self, what, x0=True):
        """Returns the :class:`gearmodel.paper.perturbation.Numerics` of the variant, or
        raises NotRun where ``what`` does not run under it."""
        from .. import perturbation as ps
        v = self.variant
        if v is None:
            return ps.BOOK
        if v.scheme != "rk4":
            v.not_run(f"{what} needs a perturbed model, which the split scheme does not take")
        if v.grid != 1 or v.every != 1:
            v.not_run(f"{what} runs at fixed frequencies, not on a grid")
        if v.x0 is not None and not x0:
            v.not_run(f"{what} runs its noisy diagrams from the paper's state only (cost)")
        return v.numerics()

    def compare_sections(self):
        """Returns :func:`gearmodel.paper.perturbation.compare_sections` (claim R1).

        Returns
        -------
        list of dict
        """
        nm = self._numerics("compare_sections")
        from .. import perturbation as ps
        return self._once("compare_sections", lambda: ps.compare_sections(
            self.quick, self.ref, numerics=nm))

    def spectra(self):
        """Returns :func:`gearmodel.paper.perturbation.spectra` (claim R2).

        Returns
        -------
        dict
        """
        nm = self._numerics("spectra")
        from .. import perturbation as ps
        return self._once("spectra", lambda: ps.spectra(self.quick, self.ref, numerics=nm))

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
        self._numerics("structure", x0=False)
        from .. import perturbation as ps
        if self.variant is None:
            return self._once(("structure", case), lambda: ps.structure(self.quick, case))
        return self._once(("structure", case), lambda: ps.structure(
            self.quick, case, diagrams=(self.diagram("baseline"), self.variant.diagram(
                case, self._settings["main"], self.ref, lyapunov=False))))

    def torus_check(self, case, kind="main"):
        """Returns the :class:`gearmodel.paper.tori.TorusCheck` of the diagram of ``case``
        (the second check of its "quasi-periodic" frequencies, computed once), rerun with
        the sweep settings, step and initial state the diagram was run with (under a
        split-step variant the rerun is plain RK4 at the variant's step: the check has
        no split-step scheme).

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
            d, (s, h) = self.diagram(case, kind), self.sweep(case, kind)
            p = study.case_params(case)
            x0 = None if self.variant is None else self.variant.x0
            return tori.check(d, p, s, h, x0=x0, seed=s.seed if p.perturbed else None)
        return self._once(("torus_check", case, kind), compute)
