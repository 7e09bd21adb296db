chapter: '3'
title: Patient workspace registration
notebook: notebooks/ch03_registration.ipynb
claims:
- id: ch3.eq48.translation
  source: Eq. (48)
  quantity: x component of the least-squares translation P, in the centroids of Eq. (44)
  unit: '-'
  kind: expression
  thesis: PCt_x - (R_11*PCm_x + R_12*PCm_y + R_13*PCm_z)
  ours: -PCm_x*R_11 - PCm_y*R_12 - PCm_z*R_13 + PCt_x
  tolerance: {}
  status: reproduced
  evidence: independent
  note: 'Printed as $P = [PC_t - R\,PC_m]^T$. The centroids are named $CP_x$ in Eq. {eq}`eq-44`, and the
    transpose is spurious: with points as columns (Eq. {eq}`eq-44`) $PC_t - R\,PC_m$ is already the column
    Eq. {eq}`eq-50` needs; the ${}^T$ belongs to MATLAB''s row-vector convention, where the line would
    read `PC_t - PC_m*R''`.'
- id: ch3.eq47.reflection
  source: Eq. (47)
  quantity: 'det R of R = V Uᵀ as printed, least over the two valid SVDs of H for the Fig. 6.2 points
    (thesis implies 1: ''Rotation matrix is calculated as R = VU^T'')'
  unit: '-'
  thesis: 1.0
  ours: -1.0
  tolerance:
    abs: 1.0e-09
  status: deviates
  evidence: independent
  cause: demonstrated
  note: Eq. {eq}`eq-47` omits the reflection guard. For coplanar fiducials (any three points, as in §6.2;
    the four {ref}`Table 6.1 <tab-6-1-landmarks>` landmarks, all at $z$ = 19 mm) $H$ has a zero singular
    value, both signs of its singular vectors give a valid SVD, and for one of them $V U^T$ is a reflection
    (determinant -1); which one a LAPACK build returns is not specified. The fix (Arun et al. 1987; Umeyama
    1991) is $R = V \operatorname{diag}(1, 1, \det(V U^T))\, U^T$, as in `mbotlib.registration.svd_register`.
    A reflection maps points off the fiducial plane (the drilling target) to their mirror images.
- id: ch3.eq47.least_squares
  source: §3.1, Eq. (44)-(48)
  quantity: 'rotation angle between Eq. (44)-(48) (with the reflection guard) and the least-squares optimum
    (scipy Kabsch), Fig. 6.2 points (thesis implies 0: ''optimal in terms of least square error'')'
  unit: deg
  thesis: 0.0
  ours: 0.0
  tolerance:
    abs: 1.0e-06
  regression:
    abs: 1.0e-09
  status: reproduced
  evidence: independent
  note: With the reflection guard; Horn's quaternion solution [19] (the thesis's `AOQ_validation`) agrees
    to 10⁻¹⁴°.
