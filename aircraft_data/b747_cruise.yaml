# Boeing 747-100 in cruise: 40 000 ft, Mach 0.8, stability axes.
# Primary source: Heffley & Jewell, "Aircraft Handling Qualities Data", NASA CR-2144 (1972),
# as tabulated in Etkin & Reid, "Dynamics of Flight: Stability and Control", 3rd ed.
# (Wiley, 1996), §6.2 / §6.5 and Tables 6.1 / 6.5; the same data are printed in the UC3M
# "Advanced Flight Mechanics" lecture notes (Sanjurjo Rivo et al.), 'B-747 Data' slides.
# Known errors in those notes (not used here): the dimensional M_w printed as -1.563e4 is a typo for
# -1.563e5; the printed lateral A matrix is corrupt (rows 3-4 copied from the longitudinal one).
# This file therefore gives the nondimensional derivatives, and the plant is rebuilt from them.
format: fcsdesign-aircraft/1
name: Boeing 747 (cruise, 40 000 ft, M 0.8)
mil_class: III
category: B
units: SI
source: "Heffley & Jewell, NASA CR-2144 (1972), as tabulated in Etkin & Reid (1996) §6.2"
gravity: 9.81            # the UC3M notes' SI A matrices use g = 9.81 m/s^2
geometry:
  S: 511.0               # m^2
  b: 59.64               # m
  cbar: 8.324            # m
  source: "Heffley & Jewell, NASA CR-2144 (1972), via Etkin & Reid (1996) §6.2"
mass:
  W: 2.83176e6           # N  (m = W/g = 288 660.55 kg)
  source: "Heffley & Jewell, NASA CR-2144 (1972), via Etkin & Reid (1996) §6.2"
inertia:                 # kg m^2, stability axes
  Ix: 0.247e8
  Iy: 0.449e8
  Iz: 0.673e8
  Ixz: -0.212e7          # Etkin's I_zx; negative in stability axes (flipping it destabilises the Dutch roll)
  axes: stability
  source: "Heffley & Jewell, NASA CR-2144 (1972), via Etkin & Reid (1996) §6.2"
conditions:
  cruise_40kft_M08:
    altitude: 12192.0    # m (40 000 ft)
    V: 235.9             # m/s true airspeed (M 0.8)
    rho: 0.3045          # kg/m^3, as printed with the data (not the ISA value)
    theta0: 0.0          # level cruise
    CL: 0.654            # = C_W0
    CD: 0.043
    source: "Heffley & Jewell, NASA CR-2144 (1972), via Etkin & Reid (1996) §6.2"
    longitudinal:
      form: nondimensional
      axes: stability
      source: >-
        Aerodynamic derivatives: Etkin & Reid (1996) Table 6.1 (Heffley & Jewell data).
        Elevator column: derived from Etkin & Reid's B-747 elevator transfer-function
        numerators in English units (as printed in the UC3M notes, 'Response to elevator'):
        b = [-1.88e-4 ft/s^2, -17.85 ft/s^2, -1.158 1/s^2, 0] per rad, the B column that
        reproduces all four numerators with Etkin & Reid's English-unit A; the elevator
        derivatives Etkin & Reid tabulate for the same B-747 condition are CX_de = -3.818e-6,
        CZ_de = -0.3648, Cm_de = -1.444 (within 1.3 %). Throttle: Etkin & Reid §7.7 assume a thrust derivative X_dp = 0.3 m g per
        unit throttle with Z_dp = M_dp = 0, i.e. CX_dt = 0.3 C_W0.
      derived: [CX_de, CZ_de, Cm_de, CX_dt]
      CX_u: -0.1080
      CX_alpha: 0.2193
      CX_q: 0.0
      CX_alphadot: 0.0
      CZ_u: -0.1060
      CZ_alpha: -4.920
      CZ_q: -5.921
      CZ_alphadot: 5.896
      Cm_u: 0.1043
      Cm_alpha: -1.023
      Cm_q: -23.92
      Cm_alphadot: -6.314
      CX_de: -3.8206e-6
      CZ_de: -0.36035
      Cm_de: -1.44531
      CX_dt: 0.19622      # 0.3 * C_W0, C_W0 = 0.654067
      CZ_dt: 0.0
      Cm_dt: 0.0
    lateral:
      form: nondimensional
      axes: stability
      source: >-
        Aerodynamic derivatives: Etkin & Reid (1996) Table 6.5 (Heffley & Jewell data).
        Control derivatives (not in the UC3M notes): Etkin & Reid (1996) Table 7.3, B-747 at
        40 000 ft, M 0.8, stability axes, in Etkin's aileron convention (positive delta_a =
        right aileron trailing edge down, so Cl_da < 0); flipped on load to this workbench's
        right-wing-down-positive convention (aileron_sign is per file, see below). The same
        digits are typed in MIT 16.333 (J. How, 2004) "B747 lateral dynamics from Etkin and
        Reid" and other course material.
      CY_beta: -0.8771
      CY_p: 0.0
      CY_r: 0.0
      Cl_beta: -0.2797
      Cl_p: -0.3295
      Cl_r: 0.304
      Cn_beta: 0.1946
      Cn_p: -0.04073
      Cn_r: -0.2737
      CY_da: 0.0
      CY_dr: 0.1146
      Cl_da: -1.368e-2
      Cl_dr: 6.976e-3
      Cn_da: -1.973e-4
      Cn_dr: -0.1257
aileron_sign: etkin      # the lateral control derivatives above use Etkin's aileron sign
