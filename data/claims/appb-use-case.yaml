chapter: B
title: Use case
notebook: notebooks/appB_use_case.ipynb
claims:
- id: appB.ready_pose
  source: §2.7, p. 20; Appendix B step 1, p. 77
  quantity: the ready pose the controller is set to in step 1
  unit: deg
  kind: number
  thesis:
  - 15
  - 30
  - 0
  - 120
  - 0
  - 60
  ours:
  - 15.0
  - 30.0
  - 0.0
  - 90.0
  - 0.0
  - 60.0
  tolerance:
    abs: 0.001
  status: deviates
  evidence: companion
  cause: demonstrated
  note: 'The printed ready pose has $q_4$ = 120°, outside the first-octant joint limits of §6.1.2 (0 ≤
    $q_4$ ≤ 90°) that the firmware enforces: the firmware rejects it with error:9 joint limit.  A genuine
    inconsistency of the thesis (its ready pose was chosen from the singularity analysis of §2.7, its
    workspace bounds in §6.1.2).  Ours is the admissible pose nearest to it, [15, 30, 0, 90, 0, 60], from
    which the use case continues.'
