"""mbotlib: the library behind mbot-book, the reproducible companion to B. A. Mendis,
*Design and Analysis of a Robotic Surgical Manipulator for Cochleostomy* (MSc thesis,
University of Moratuwa, 2015).

One concept per module:

* the thesis as data: ``data`` (tables and scalars), ``units``, ``claims`` (the ledger);
* Chapter 2: ``transforms``, ``kinematics``, ``symbolic`` (SymPy derivations), ``workspace``,
  ``reconstruction`` (the lost cells of Table 2.1), ``dynamics``, ``trajectory``;
* Chapter 3: ``registration``;
* Chapter 4 and Appendix A: ``identification``, ``drive``, ``control`` (design),
  ``simulation`` (the cascaded loop in time);
* Chapter 6: ``resolved_rate``.

The forward and inverse kinematics, the Jacobian and the Newton–Euler dynamics run compiled:
their equations are written once, on traced components (``_components``), and emitted as C
(``_codegen`` writes ``_kernels.c``; ``setup.py`` builds it).

Two layers sit on top of these and are never imported by them:

* ``controller``: the firmware's side (Chapter 5 and Appendix C): ``protocol``, ``client``,
  ``firmware`` (its numbers, from its source), ``sim`` (the simavr harness), ``fil`` (firmware
  in the loop), ``cli`` (the ``mbot`` command);
* ``presentation``: what the book shows: ``plotting``, ``tables`` (Markdown), ``diagrams``,
  ``viz`` (the 3-D model) and ``static_scene`` (its offline HTML).

All quantities are SI (m, kg, s, rad) unless a name says otherwise.
"""

__version__ = "0.1.0"
