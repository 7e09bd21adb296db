chapter: '1'
title: Introduction
notebook: notebooks/ch01_introduction.ipynb
claims:
- id: ch1.clinical.mastoid_depth
  source: §1.1
  quantity: depth of the mastoidectomy cavity
  unit: mm
  thesis: 35
  ours: null
  tolerance: {}
  status: not-reproducible
  evidence: input
  note: A clinical or anatomical figure cited from observation and the literature [1-3]; it is an input
    to the design, not something a computation can reproduce.
- id: ch1.clinical.burr_clearance
  source: §1.1
  quantity: closest approach of the burr to critical structures
  unit: mm
  thesis: 1
  ours: null
  tolerance: {}
  status: not-reproducible
  evidence: input
  note: A clinical or anatomical figure cited from observation and the literature [1-3]; it is an input
    to the design, not something a computation can reproduce.
- id: ch1.clinical.facial_recess
  source: §1.1
  quantity: separation of the facial nerve and the chorda tympani
  unit: mm
  thesis: 2
  ours: null
  tolerance: {}
  status: not-reproducible
  evidence: input
  note: A clinical or anatomical figure cited from observation and the literature [1-3]; it is an input
    to the design, not something a computation can reproduce.
- id: ch1.clinical.cochleostomy_diameter
  source: §1.1
  quantity: diameter of the cochleostomy
  unit: mm
  thesis:
  - 0.5
  - 1.0
  ours: null
  tolerance: {}
  status: not-reproducible
  evidence: input
  note: A clinical or anatomical figure cited from observation and the literature [1-3]; it is an input
    to the design, not something a computation can reproduce.
- id: ch1.clinical.placement_tolerance
  source: §1.1
  quantity: placement tolerance of an ideal cochleostomy
  unit: mm
  thesis: 0.3
  ours: null
  tolerance: {}
  status: not-reproducible
  evidence: input
  note: A clinical or anatomical figure cited from observation and the literature [1-3]; it is an input
    to the design, not something a computation can reproduce. The registration notebook (Chapter 3) compares
    the companion's simulated targeting error with it.
- id: ch1.fig1_1
  source: Fig. 1.1
  quantity: 'photograph: cochlear implant surgery at the LRH'
  unit: '-'
  thesis: null
  ours: null
  tolerance: {}
  status: not-reproducible
  evidence: input
  note: A photograph taken by the author at the Lady Ridgeway Hospital; not published as data, and not
    computational.
- id: ch1.fig1_2
  source: Fig. 1.2
  quantity: 'photograph: preparation for cochleostomy'
  unit: '-'
  thesis: null
  ours: null
  tolerance: {}
  status: not-reproducible
  evidence: input
  note: A photograph taken by the author at the Lady Ridgeway Hospital; not published as data, and not
    computational.
- id: ch1.fig1_3
  source: Fig. 1.3
  quantity: 'photograph: typical cochleostomy procedure'
  unit: '-'
  thesis: null
  ours: null
  tolerance: {}
  status: not-reproducible
  evidence: input
  note: An image from Cochlear Ltd.; not published as data, and not computational.
