"""The systems: the gear model of Zhang et al. (parameters, state layout, right-hand
side and Jacobian, perturbations, frequency axis, the ensemble engine) and textbook
systems with published answers. Imports only :mod:`gearmodel.dynamics`."""
