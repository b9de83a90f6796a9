# fcsdesign default uncertainty model: typical accuracy of wind-tunnel / flight-test
# derivatives and of mass properties, for Monte Carlo and corner (worst-case) sweeps.
#
# Format: fcsdesign-uncertainty/1 (see fcsdesign.aircraft.uncertainty.load_uncertainty).
# "relative" is a fraction of the nominal value (0.10 = 10 %). Every parameter here is
# UNIFORM: the spread is the half-width of the interval (+-10 % means anywhere in
# [0.9, 1.1] x nominal), the form in which the cited sources state their bounds.
#
# Sources and what is judgement:
# * +-10 % on each aerodynamic coefficient: G. Ferreres, "A Practical Approach to
#   Robustness Analysis with Aeronautical Applications", Kluwer Academic / Plenum (1999),
#   whose rigid transport-aircraft lateral model is used in MathWorks' Robust Control
#   Toolbox example "Real Mu Analysis": "The state equations depend on 14 aerodynamic
#   coefficients, each coefficient having 10 percent uncertainty" (sideslip and rate
#   derivatives among them). Used here for the static derivatives (Cm_alpha, CZ_alpha,
#   CY_beta, Cl_beta, Cn_beta) and the control derivatives of both axes.
# * +-10 % on the moments of inertia: H. W. Kirschbaum, "Estimation of moments of inertia
#   of airplanes from design data", NACA Technical Note (July 1936): "the moments of inertia
#   can be estimated within 10 percent" from component weights and locations.
# * ENGINEERING JUDGEMENT (not from the sources above), stated as such:
#   - +-20 % on the rate (damping) and alpha-dot derivatives (Cm_q, Cm_alphadot, CZ_q,
#     CZ_alphadot, Cl_p, Cl_r, Cn_p, Cn_r, CY_p, CY_r): Ferreres applies 10 % to his rate
#     derivatives too; this file doubles it because rate derivatives come from
#     forced-oscillation rigs, semi-empirical methods or flight identification and are
#     known less well than the static ones (set them to 0.10 to follow the source);
#   - +-20 % on the speed derivatives (CX_u, CZ_u, Cm_u) and CX_alpha (thrust/drag
#     book-keeping and compressibility make them the least certain longitudinal terms);
#   - +-3 % on the mass (fuel state and payload within one condition) and +-20 % on the
#     product of inertia Ixz (small and sensitive to the axis definition).
# Correlations: none by default (the sources treat the coefficients as independent).
# The corners list picks the parameters of the two shipped loops (yaw damper: directional
# stability, yaw damping, rudder power; pitch hold: static margin, pitch damping, elevator
# power) for a 2^6 = 64-corner worst-case enumeration.
format: fcsdesign-uncertainty/1
name: typical wind-tunnel / flight-test accuracy (default)
source: >-
  Ferreres (1999) A Practical Approach to Robustness Analysis with Aeronautical Applications
  (10 % per aerodynamic coefficient, as in MathWorks' "Real Mu Analysis" example);
  Kirschbaum, NACA TN, July 1936 (inertias within 10 %); rate, speed and mass spreads are
  engineering judgement (see the comments in this file)
distribution: uniform
parameters:
  # longitudinal, static and control (Ferreres 1999: 10 %)
  CZ_alpha: {relative: 0.10}
  Cm_alpha: {relative: 0.10}
  CZ_de: {relative: 0.10}
  Cm_de: {relative: 0.10}
  # longitudinal, speed and drag terms (judgement: 20 %)
  CX_u: {relative: 0.20}
  CZ_u: {relative: 0.20}
  Cm_u: {relative: 0.20}
  CX_alpha: {relative: 0.20}
  # longitudinal, rate and alpha-dot (judgement: 20 %)
  CZ_q: {relative: 0.20}
  Cm_q: {relative: 0.20}
  CZ_alphadot: {relative: 0.20}
  Cm_alphadot: {relative: 0.20}
  # lateral-directional, static and control (Ferreres 1999: 10 %)
  CY_beta: {relative: 0.10}
  Cl_beta: {relative: 0.10}
  Cn_beta: {relative: 0.10}
  CY_dr: {relative: 0.10}
  Cl_da: {relative: 0.10}
  Cl_dr: {relative: 0.10}
  Cn_da: {relative: 0.10}
  Cn_dr: {relative: 0.10}
  # lateral-directional, rate (judgement: 20 %)
  CY_p: {relative: 0.20}
  CY_r: {relative: 0.20}
  Cl_p: {relative: 0.20}
  Cl_r: {relative: 0.20}
  Cn_p: {relative: 0.20}
  Cn_r: {relative: 0.20}
  # mass properties (Kirschbaum 1936: inertias within 10 %; mass and Ixz: judgement)
  mass: {relative: 0.03}
  Ix: {relative: 0.10}
  Iy: {relative: 0.10}
  Iz: {relative: 0.10}
  Ixz: {relative: 0.20}
corners: [Cn_beta, Cn_r, Cn_dr, Cm_alpha, Cm_q, Cm_de]
