# North American (Ryan) Navion, a four-seat single-engine general-aviation airplane, in sea-level
# cruise at 176 ft/s (M 0.158), stability axes.
# Primary source: R. C. Nelson, "Flight Stability and Automatic Control", 2nd ed. (McGraw-Hill,
# 1998), Appendix B "Data for airplane A: general aviation airplane (Navion)" (geometry, mass,
# inertia and the nondimensional derivatives below), used in Nelson's Examples 4.3 (p. 158,
# longitudinal modes) and 5.3 (pp. 199-200, lateral modes). The data go back to Teper, "Aircraft
# Stability and Control Data", STI TR 176-1 (1969). This is also the general-aviation airplane of
# the "2025 PPTX" stability and control lecture slides ('A general aviation airplane'), which
# print its geometry and inertia but not its derivatives.
# Cross-checks (not sources): the dimensional derivatives implied by these coefficients
# (L_beta = -15.98 1/s^2, L_p = -8.402 1/s, L_r = 2.193 1/s, N_beta = 4.495 1/s^2, N_p = -0.3498 1/s,
# N_r = -0.7605 1/s, L_da = 28.98 1/s^2 and N_da = -0.2218 1/s^2 right-wing-down positive,
# N_dr = -4.597 1/s^2, Z_de = -28.17 ft/s^2, M_w = -0.05 1/(ft s)) agree digit for digit with
# E. B. Jackson's Navion linear model (LaRCsim navion_aero.c, after R. Cannon, Stanford AA271,
# 1988) and with the matrices Nelson prints on pp. 158 and 199.
format: fcsdesign-aircraft/1
name: Navion (sea level, 176 ft/s)
mil_class: I
category: B
units: US
source: "Nelson (1998) Flight Stability and Automatic Control, 2nd ed., Appendix B (airplane A, Navion)"
gravity: 32.2              # ft/s^2, Nelson's value
aileron_sign: etkin        # Cl_da < 0 below: positive delta_a = right aileron trailing edge down
geometry:
  S: 184.0                 # ft^2 (the slides' 180 ft^2 / 16.7225 m^2 differs; Nelson prints 184)
  b: 33.4                  # ft
  cbar: 5.7                # ft
  source: "Nelson (1998) Appendix B, Navion"
mass:
  W: 2750.0                # lbf
  source: "Nelson (1998) Appendix B, Navion"
inertia:                   # slug ft^2
  Ix: 1048.0
  Iy: 3000.0
  Iz: 3530.0
  Ixz: 0.0
  axes: stability
  source: "Nelson (1998) Appendix B, Navion (Ixz = 0 as tabulated)"
conditions:
  sea_level_cruise:
    altitude: 0.0          # ft
    V: 176.0               # ft/s true airspeed
    rho: 0.002377          # slug/ft^3
    theta0: 0.0            # level flight
    CL: 0.41               # Nelson's C_L0 (C_W0 from W, rho, V, S is 0.406)
    CD: 0.05               # Nelson's C_D0
    source: "Nelson (1998) Appendix B, Navion: sea level, M 0.158, U0 = 176 ft/s"
    longitudinal:
      form: nondimensional
      axes: stability
      source: >-
        Nelson (1998) Appendix B, Navion: C_L0 = 0.41, C_D0 = 0.05, C_Lalpha = 4.44, C_Dalpha =
        0.33, C_malpha = -0.683, C_Lalphadot = 0, C_malphadot = -4.36, C_Lq = 3.8, C_mq = -9.96,
        C_LM = C_DM = C_mM = 0, C_Ldelta_e = 0.355, C_mdelta_e = -0.923. Converted to Etkin's body
        force coefficients (Nelson Table 4.2 / Etkin & Reid 1996 Table 4.4): CX_u = -(2 C_D0 +
        C_Du) with C_Du = 0 and no thrust term (as in Nelson's X_u = -0.045 1/s), CX_alpha = C_L0 -
        C_Dalpha, CZ_u = -C_Lu = 0, CZ_alpha = -(C_Lalpha + C_D0), CZ_q = -C_Lq, CZ_alphadot =
        -C_Lalphadot, CX_de = -C_Ddelta_e = 0, CZ_de = -C_Ldelta_e. Throttle (not in Nelson):
        estimated from the engine power, 205 hp (Continental E-185, Navion A take-off rating) at a
        propeller efficiency of 0.8: T_max = 0.8 * 205 * 550 / 176 = 512.5 lbf at 176 ft/s,
        CX_dt = T_max / (0.5 rho V^2 S) = 0.0757 per unit throttle, thrust line through the CG
        (CZ_dt = Cm_dt = 0); trim thrust = drag = C_D0 q S = 339 lbf, i.e. about 66 % throttle.
      derived: [CX_u, CX_alpha, CZ_u, CZ_alpha, CZ_q, CZ_alphadot, CX_de, CZ_de, CX_dt, CZ_dt, Cm_dt]
      CX_u: -0.10
      CX_alpha: 0.08
      CX_q: 0.0
      CX_alphadot: 0.0
      CZ_u: 0.0
      CZ_alpha: -4.49
      CZ_q: -3.8
      CZ_alphadot: 0.0
      Cm_u: 0.0
      Cm_alpha: -0.683
      Cm_q: -9.96
      Cm_alphadot: -4.36
      CX_de: 0.0
      CZ_de: -0.355
      Cm_de: -0.923
      CX_dt: 0.0757
      CZ_dt: 0.0
      Cm_dt: 0.0
    lateral:
      form: nondimensional
      axes: stability
      source: >-
        Nelson (1998) Appendix B, Navion: C_Ybeta = -0.564, C_lbeta = -0.074, C_nbeta = 0.0701,
        C_lp = -0.410, C_np = -0.0575, C_lr = 0.107, C_nr = -0.125, C_Ydelta_r = 0.157,
        C_ndelta_r = -0.072, C_ldelta_a = -0.134 (Etkin aileron sign), C_Yp = C_Yr = 0 (neglected,
        as in Nelson's Example 5.3). C_nbeta = 0.0701 reproduces Nelson's N_beta = 4.49 1/s^2 (some
        transcriptions round it to 0.071). C_ldelta_r: transcriptions of Appendix B differ (0.0107
        and 0.107; the latter equals C_lr and is implausible for a rudder); 0.0107 is used (Jackson's
        model implies 0.0118). C_ndelta_a: transcriptions differ in sign (+/-0.0035); the sign is
        taken as adverse yaw, which matches Jackson's N_da = -0.2218 1/s^2 with L_da = +28.98 1/s^2
        (right-wing-down positive).
      derived: [Cl_dr, Cn_da]
      CY_beta: -0.564
      CY_p: 0.0
      CY_r: 0.0
      Cl_beta: -0.074
      Cl_p: -0.410
      Cl_r: 0.107
      Cn_beta: 0.0701
      Cn_p: -0.0575
      Cn_r: -0.125
      CY_da: 0.0
      CY_dr: 0.157
      Cl_da: -0.134
      Cl_dr: 0.0107
      Cn_da: 0.0035
      Cn_dr: -0.072
