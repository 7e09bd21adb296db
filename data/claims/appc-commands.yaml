chapter: C
title: List of commands
notebook: notebooks/appC_commands.ipynb
claims:
- id: appC.commands.count
  source: Appendix C.2, p. 78
  quantity: number of commands of the controller (G0 to G6)
  unit: '-'
  kind: number
  thesis: 7
  ours: 7.0
  tolerance:
    abs: 0
  status: reproduced
  evidence: companion
  note: Ours counts the G codes 0..999 that the simulated firmware does not answer with error:4 unknown
    command (`G0`–`G7`), without our extension `G7` (streamed segments).
