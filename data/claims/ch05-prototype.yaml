chapter: '5'
title: Prototype implementation
notebook: notebooks/ch05_prototype.ipynb
claims:
- id: ch5.serial.baud
  source: §5.5, p. 54
  quantity: bit rate of the controller's serial interface, as configured in the simulated UART
  unit: bit/s
  kind: number
  thesis: 57600
  ours: 57142.857
  tolerance:
    rel: 0.02
  status: reproduced
  note: 'Ours is the rate the firmware actually programs: 16 MHz / (8 x (UBRR0 + 1)) with U2X0 and UBRR0
    = 34, i.e. 57142.9 bit/s, -0.79 % from nominal; an 8N1 receiver tolerates about +-2 %, which is the
    tolerance.  (Arduino''s HardwareSerial programs UBRR0 = 16 without U2X0 at this rate, +2.1 %.)'
- id: ch5.firmware.loop_period
  source: §5.3, p. 52; Eq. (52), p. 29
  quantity: fixed loop time of the joint controllers (the inner-loop sampling period)
  unit: us
  kind: number
  thesis: 800
  ours: 800.0
  tolerance:
    rel: 0.001
  regression:
    rel: 0.0001
  status: reproduced
  note: 'Ours is the mean period between rising edges of the probe pin PB0, measured cycle-exactly in
    simavr over 3.4 s of simulated time of continuous serial traffic (mbotlib.controller.sim.serial_load_script);
    here one ATmega328P runs all six joints (the thesis: two per joint-controller ATmega328).'
- id: ch5.firmware.loop_period_range
  source: §5.3, p. 52
  quantity: shortest and longest control period under continuous serial traffic (a 'fixed loop time')
  unit: us
  kind: number
  thesis:
  - 800
  - 800
  ours:
  - 800.0
  - 800.0
  tolerance:
    rel: 0.01
  status: reproduced
  note: The printed loop time is fixed; the tolerance is the firmware's 1 % jitter budget.  The timer
    interrupt waits until 512 cycles after the compare match and aligns to the cycle before it samples,
    so the period is exactly 12,800 cycles whatever the main loop was doing (its longest critical section
    is 363 cycles).
- id: ch5.firmware.outer_period
  source: Eq. (100), p. 50
  quantity: period of the outer (position) loop, between rising edges of the probe pin PB1, same run
  unit: us
  kind: number
  thesis: 3200
  ours: 3200.0
  tolerance:
    rel: 0.001
  status: reproduced
  note: ''
- id: ch5.firmware.tick_worst
  source: §4.1, p. 28; §5.3, p. 52
  quantity: worst-case duration of the control tick of all six joints (probe pin PB0 high) under continuous
    serial traffic, against the 600~800 us latency the thesis gives for a joint controller's main loop
    (two joints)
  unit: us
  kind: upper-bound
  thesis: 800
  ours: 195.312
  tolerance: {}
  status: reproduced
  note: 'Deterministic run on the simulated ATmega328P at 16 MHz (3,125 cycles); the tick''s budget is
    200 us.  Fixed-point difference equations (16 x 16-bit products, byte shifts, no division or float),
    the six joints in assembly, the outer loops staggered over the ticks.  Before the fixed-point rewrite:
    698 us worst.'
