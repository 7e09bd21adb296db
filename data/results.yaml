title: Results of our own system, beyond the thesis
notebook: notebooks/ch08_controller_redesign.ipynb
results:
- id: r8.linear.rise_inner
  source: §4.1, Eq. (53)
  quantity: velocity-loop rise time of the redesign, worst joint and inertia (linear model)
  unit: ms
  kind: upper-bound
  target: 4.8
  ours: 3.2
  tolerance:
    abs: 0
  regression:
    abs: 0.01
  status: meets
  evidence: companion
- id: r8.linear.overshoot_inner
  source: §4.1, Eq. (56)
  quantity: velocity-loop overshoot of the redesign, worst joint and inertia (linear model)
  unit: '%'
  kind: upper-bound
  target: 20
  ours: 10.38
  tolerance:
    abs: 0
  regression:
    abs: 0.1
  status: meets
  evidence: companion
- id: r8.linear.settling_inner
  source: §4.1, Eq. (54)
  quantity: velocity-loop settling time into 1 % of the redesign, worst joint and inertia (linear model)
  unit: ms
  kind: upper-bound
  target: 24
  ours: 12.8
  tolerance:
    abs: 0
  regression:
    abs: 0.01
  status: meets
  evidence: companion
- id: r8.linear.rise_outer
  source: §4.1, Eq. (60)
  quantity: position-loop rise time of the redesign, worst joint and inertia (linear model)
  unit: ms
  kind: upper-bound
  target: 19.2
  ours: 16.0
  tolerance:
    abs: 0
  regression:
    abs: 0.01
  status: meets
  evidence: companion
- id: r8.linear.settling_outer
  source: §4.1, Eq. (61)
  quantity: position-loop settling time of the redesign, worst joint and inertia (linear model)
  unit: ms
  kind: upper-bound
  target: 96
  ours: 35.2
  tolerance:
    abs: 0
  regression:
    abs: 0.01
  status: meets
  evidence: companion
- id: r8.linear.overshoot_outer
  source: §4.1, Eq. (62)
  quantity: position-loop overshoot of the redesign, worst joint and inertia (linear model)
  unit: '%'
  kind: upper-bound
  target: 0
  ours: 0.07
  tolerance:
    abs: 1.0
  regression:
    abs: 0.01
  status: meets
  evidence: companion
  note: '"No overshoot" (ζ = 1) held within the 1 % band the settling is measured in (Eq. (58)): an overshoot
    smaller than that never leaves the band.'
- id: r8.linear20.overshoot_outer
  source: §4.1, Eq. (62)
  quantity: position-loop overshoot of the redesign at the largest joint-2 inertia, k_m, friction and
    inertia each at ±20 % (linear model)
  unit: '%'
  kind: upper-bound
  target: 0
  ours: 1.59
  tolerance:
    abs: 1.0
  regression:
    abs: 0.01
  status: misses
  evidence: companion
  note: At k_m ×0.8 the velocity loop's gain K k_m drops, its rise time grows from 3.2 to 4.8 ms, and
    the position loop around it at K_p 100 /s passes its target by 1.6 %, beyond the 1 % band of "no overshoot";
    the same case with K raised by 1/0.8 does not overshoot. Every other case stays within 0.1 %.
- id: r8.g3.final_error_max
  source: Chapter 8, firmware in the loop
  quantity: 'G3 step of all joints from zero, 4 s: largest final error (redesign)'
  unit: counts
  kind: upper-bound
  target: 1.0
  ours: 0.61
  tolerance:
    abs: 0
  regression:
    abs: 0.05
  status: meets
  evidence: companion
- id: r8.g3.peak_to_peak_max
  source: Chapter 8, firmware in the loop
  quantity: 'G3 step of all joints from zero: largest peak-to-peak over the last second (redesign)'
  unit: counts
  kind: upper-bound
  target: 2.0
  ours: 0.0
  tolerance:
    abs: 0
  regression:
    abs: 0.05
  status: meets
  evidence: companion
- id: r8.random.final_error_max
  source: Chapter 8, firmware in the loop
  quantity: 'random steps in the octant, random inertias: largest final error (redesign)'
  unit: counts
  kind: upper-bound
  target: 1.0
  ours: 0.98
  tolerance:
    abs: 0
  regression:
    abs: 0.05
  status: meets
  evidence: companion
- id: r8.random.peak_to_peak_max
  source: Chapter 8, firmware in the loop
  quantity: 'random steps in the octant, random inertias: largest peak-to-peak over the last second (redesign)'
  unit: counts
  kind: upper-bound
  target: 2.0
  ours: 0.0
  tolerance:
    abs: 0
  regression:
    abs: 0.05
  status: meets
  evidence: companion
- id: r8.random.settling_max
  source: §4.1, Eq. (61)
  quantity: 'random steps in the octant, random inertias: longest settling into max(1 % of the step, 1
    count) from the end of the planned profile (redesign)'
  unit: ms
  kind: upper-bound
  target: 96
  ours: 24.8
  tolerance:
    abs: 0
  regression:
    abs: 1.0
  status: meets
  evidence: companion
- id: r8.random.overshoot_max
  source: §4.1, Eq. (62)
  quantity: 'random steps in the octant, random inertias: largest overshoot past the target (redesign)'
  unit: counts
  kind: upper-bound
  target: 1.0
  ours: 1.31
  tolerance:
    abs: 0
  regression:
    abs: 0.05
  status: misses
  evidence: companion
  note: '"No overshoot" (ζ = 1) read as at most one sensor count. Arriving at the end of a profiled move,
    a joint can pass its target by a little more than one count before it rests. Cause, traced on the
    worst step (joint 5 over 82°): the joint leaves the end of the 15 rad/s² braking ramp 1.1–1.4 counts
    behind at 0.14–0.18 rad/s, 3.4 times what the position loop asks for at that lag, and inside the last
    count the loop sees nothing (velocity estimate, error and feed-forward sign 0), so it crosses into
    the next count before it brakes. Ruled out by runs: stiction and dry friction (1.16 and 1.25 counts
    without them), the feed-forward sign change (1.08 with it held), integrator wind-up (3.22 with it
    cleared). Braking at 11 rad/s² gave 0.70 counts at most over the same steps; the planner keeps 15
    rad/s².'
- id: r8.sim20.settling_max
  source: §4.1, Eq. (61)
  quantity: 'simulate_cascade, steps of 1-10 counts at the corners of friction, k_m and inertia at ±20
    %: longest settling into one count (redesign)'
  unit: ms
  kind: upper-bound
  target: 96
  ours: 99.0
  tolerance:
    abs: 0
  regression:
    abs: 1.0
  status: misses
  evidence: companion
  note: At friction ×1.2 and k_m ×0.8 the drive breaks away only at 1.5 V (95 mA × 1.2 / 0.8 through R_a);
    the feed-forward with one count of error gives 1.04 V, so a one-count step waits for the integrator
    and settles just beyond 96 ms. Every other corner settles within 40 ms (the per-corner table).
- id: r8.sim20.overshoot_max
  source: §4.1, Eq. (62)
  quantity: 'simulate_cascade, steps of 1-10 counts at the corners of friction, k_m and inertia at ±20
    %: largest overshoot past the target (redesign)'
  unit: counts
  kind: upper-bound
  target: 1.0
  ours: 1.08
  tolerance:
    abs: 0
  regression:
    abs: 0.05
  status: misses
  evidence: companion
  note: 'The same corner (friction ×1.2, k_m ×0.8): the one-count step that waits for the integrator slips
    past the count nearest its target by a little more than one count.'
- id: r8.fig6_8.position_error
  source: §6.4, Fig. 6.8 scenario
  quantity: positioning error along the 1-57 deg LSPB, firmware in the loop (redesign)
  unit: rad
  kind: upper-bound
  target: 0.001
  ours: 0.00077
  tolerance:
    abs: 0
  regression:
    abs: 2.0e-05
  status: meets
  evidence: companion
- id: r8.tick.worst
  source: Chapter 8, firmware in the loop
  quantity: worst control tick over every load measured (randomised hostile serial traffic, six seeds;
    the fixed serial load; the critical-section script), redesign build
  unit: us
  kind: upper-bound
  target: 200
  ours: 184.38
  tolerance:
    abs: 0
  regression:
    abs: 0.5
  status: meets
  evidence: companion
