title: Results of our own system, beyond the thesis
notebook: notebooks/ch08_controller_redesign.ipynb
results:
- id: r8.linear.rise_inner
  source: §4.1.1, Eq. (53)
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
  source: §4.1.1, Eq. (56)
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
- id: r8.linear.rise_outer
  source: §4.1.1, Eq. (60)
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
  source: §4.1.1, Eq. (61)
  quantity: position-loop settling time of the redesign, worst joint and inertia (linear model)
  unit: ms
  kind: upper-bound
  target: 96
  ours: 28.8
  tolerance:
    abs: 0
  regression:
    abs: 0.01
  status: meets
  evidence: companion
- id: r8.g3.final_error_max
  source: Chapter 8, firmware in the loop
  quantity: 'G3 step of all joints from zero, 4 s: largest final error (redesign)'
  unit: counts
  kind: upper-bound
  target: 1.0
  ours: 0.58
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
  ours: 0.94
  tolerance:
    abs: 0
  regression:
    abs: 0.05
  status: meets
  evidence: companion
- id: r8.fig6_8.position_error
  source: §6.4, Fig. 6.8 scenario
  quantity: positioning error along the 1-57 deg LSPB, firmware in the loop (redesign)
  unit: rad
  kind: upper-bound
  target: 0.001
  ours: 0.00069
  tolerance:
    abs: 0
  regression:
    abs: 2.0e-05
  status: meets
  evidence: companion
- id: r8.tick.worst
  source: Chapter 8, firmware in the loop
  quantity: worst control tick under randomised hostile serial traffic, six seeds (redesign build)
  unit: us
  kind: upper-bound
  target: 200
  ours: 198.75
  tolerance:
    abs: 0
  regression:
    abs: 0.5
  status: meets
  evidence: companion
