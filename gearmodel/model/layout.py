"""Layout of the float64 parameter vector ``p`` read by the gear kernels.

Numba freezes module globals at compile time, so only these fixed indices live here; every
physical value is in ``p`` (built by :meth:`gearmodel.GearParams.pack`).
"""

OMEGA = 0
# GearParams fields copied verbatim into p
FIELD_INDEX = {
    "z1": 1, "z2": 2,
    "gamma_px": 3, "gamma_py": 4, "gamma_gx": 5, "gamma_gy": 6,
    "gamma_h1": 7, "gamma_h2": 8, "gamma_h3": 9,
    "eta_px": 10, "eta_py": 11, "eta_gx": 12, "eta_gy": 13,
    "eta_h": 14, "eps": 15, "k_w": 16,
    "e_v": 18,
    "F_px": 19, "F_py": 20, "F_gx": 21, "F_gy": 22, "F0": 23,
    "rho_p": 24, "rho_g": 25,
    "mu0": 29, "kappa": 30, "sigma_c": 31, "R_p": 32,
    "alpha_A": 33, "alpha_C": 34, "alpha_D": 35, "t_pass": 36,
}
Z1, Z2 = 1, 2
G_PX, G_PY, G_GX, G_GY, G_H1, G_H2, G_H3 = 3, 4, 5, 6, 7, 8, 9
E_PX, E_PY, E_GX, E_GY, ETA_H, EPS, K_W = 10, 11, 12, 13, 14, 15, 16
KW_MODE = 17          # 0 amplitude, 1 phase
E_V = 18
F_PX, F_PY, F_GX, F_GY, F_0 = 19, 20, 21, 22, 23
RHO_P, RHO_G = 24, 25
ECC_MODE = 26         # 0 (w/z)^2 everywhere, 1 literal (w^2/z1 in eq. 11)
MESH_SIGN = 27        # 0 corrected, 1 literal
FRICTION = 28         # 0 none, 1 Coulomb, 2 smoothed Coulomb
MU0, KAPPA, SIGMA_C, R_P = 29, 30, 31, 32
ALPHA_A, ALPHA_C, ALPHA_D, T_PASS = 33, 34, 35, 36

# perturbation slots, written by the engine before every step (noise_offset = NOISE0)
NOISE0 = 40
D_PX, D_PY, D_GX, D_GY, D_CH1, D_CH2, D_CH3, D_EPS, D_F, D_OMEGA, PHI = range(40, 51)
N_NOISE = 11
NP = 51

#: GearParams standard-deviation fields in the order of the first ten noise slots
SIGMA_FIELDS = ("sigma_px", "sigma_py", "sigma_gx", "sigma_gy", "sigma_ch1", "sigma_ch2",
                "sigma_ch3", "sigma_eps", "sigma_F", "sigma_omega")

#: names of the ten states x1..x10 (0-based index = number - 1)
STATE_NAMES = ("y_p", "y_p'", "x_p", "x_p'", "y_g", "y_g'", "x_g", "x_g'", "delta",
               "delta'")
