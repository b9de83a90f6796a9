# Tuned gains written by `fcsdesign tune` (fcsdesign.tuning.stored); `check` and `report`
# use them instead of re-tuning. Re-tune with `fcsdesign tune` or `--retune`.
format: fcsdesign-gains/1
design: pitch_attitude
entries:
- aircraft: Boeing 747 (cruise, 40 000 ft, M 0.8)
  conditions:
  - cruise_40kft_M08
  gains:
    k_p: -1.499238917072617
    k_i: -0.2250000000002781
    k_q: -0.6388274195733624
  tuned:
    seed: 0
    method: 'spec-driven tuning (CONDUIT phases: Level 1 first, then the soft objectives)
      of k_p, k_i, k_q over 1 condition(s): 16 Sobol starts (seed 0), SLSQP refinement
      of the 3 best; 479 evaluations; worst normalised margin +0.053'
schedules: []
