/* The probe pins, timed exactly in CPU cycles: PB0 (high from the sampling instant to the end of
 * each control tick), PB1 (the ticks that start an outer period), PC0 (from the timer
 * interrupt's entry to the sampling instant: the synchronising spin), PC1 (a streamed segment
 * is running). */
#ifndef MBOT_SIM_PROBES_H
#define MBOT_SIM_PROBES_H

#include <stdint.h>

#include <sim_avr.h>

#include "trace.h"

typedef struct {
	uint64_t count, sum, min, max;
} stats_t;

typedef struct {
	uint64_t ticks;          /* rising edges */
	stats_t high, period;    /* high time, rise-to-rise period [cycles] */
	avr_cycle_count_t rise;
	int level;
} probe_t;

typedef struct {
	avr_t *avr;
	trace_t *trace;          /* the pins' edges go to the trace when it is open */
	probe_t tick, outer, entry;
	stats_t outer_ticks, other_ticks;  /* tick high time, by whether PB1 rose in the tick */
	int tick_is_outer;
} probes_t;

void probes_attach(probes_t *probes, avr_t *avr, trace_t *trace);

#endif
