/* Layout of the float64 parameter vector p shared by the C references gear_rk4.c and
   gear_ensemble.c: must equal gearmodel/model/layout.py (each program prints it with its
   "layout" command and bench/run.py compares). */
#ifndef GEAR_LAYOUT_H
#define GEAR_LAYOUT_H
#define OMEGA 0
#define Z1 1
#define Z2 2
#define G_PX 3
#define G_PY 4
#define G_GX 5
#define G_GY 6
#define G_H1 7
#define G_H2 8
#define G_H3 9
#define E_PX 10
#define E_PY 11
#define E_GX 12
#define E_GY 13
#define ETA_H 14
#define EPS 15
#define K_W 16
#define KW_MODE 17
#define E_V 18
#define F_PX 19
#define F_PY 20
#define F_GX 21
#define F_GY 22
#define F_0 23
#define RHO_P 24
#define RHO_G 25
#define ECC_MODE 26
#define MESH_SIGN 27
#define FRICTION 28
#define MU0 29
#define KAPPA 30
#define SIGMA_C 31
#define R_P 32
#define ALPHA_A 33
#define ALPHA_C 34
#define ALPHA_D 35
#define T_PASS 36
#define NOISE0 40
#define D_PX 40
#define D_PY 41
#define D_GX 42
#define D_GY 43
#define D_CH1 44
#define D_CH2 45
#define D_CH3 46
#define D_EPS 47
#define D_F 48
#define D_OMEGA 49
#define PHI 50
#define N_NOISE 11
#define NP 51
#endif
