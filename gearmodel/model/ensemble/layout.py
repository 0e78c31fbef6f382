"""The rows of the tabulated lanes' flat buffers: which row of the per-lane constants A,
the forcing slots F and the integer lane data I holds what (row k of lane l at
``k * LANES + l``, :mod:`gearmodel.model.ensemble.lanes`).
"""

# rows of the per-lane constant buffer A
A1S, A1C, A2R, AER, HR = range(5)
# rows of the per-lane forcing buffer F (one stage's forcing of every lane)
F_ETA, F_MU, F_STH, F_S1, F_C1, F_S2, F_C2 = range(7)
NF = 7
# rows of the per-lane integer buffer I: steps per period, first table row, the even
# half-step phase index q = 2 i mod 2N, whole periods mod z1 and mod z2, next event step,
# samples taken
I_N, I_OFF, I_Q, I_U1, I_U2, I_NEXT, I_K = range(7)
NI = 7
