#include "probes.h"

#include <string.h>

#include <avr_ioport.h>

static void stats_add(stats_t *s, uint64_t value)
{
	s->min = s->count ? (value < s->min ? value : s->min) : value;
	s->max = value > s->max ? value : s->max;
	s->sum += value;
	s->count++;
}

static void probe_update(probe_t *p, int value, avr_cycle_count_t now)
{
	if (value && !p->level) {
		if (p->ticks)
			stats_add(&p->period, now - p->rise);
		p->rise = now;
		p->ticks++;
	} else if (!value && p->level && p->ticks) {
		stats_add(&p->high, now - p->rise);
	}
	p->level = value != 0;
}

static void tick_edge(avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	probes_t *p = param;
	const avr_cycle_count_t now = p->avr->cycle;
	if (!value && p->tick.level && p->tick.ticks) {
		stats_add(p->tick_is_outer ? &p->outer_ticks : &p->other_ticks, now - p->tick.rise);
		p->tick_is_outer = 0;
	}
	if (value && !p->tick.level && p->trace->file)
		trace_tick(p->trace, now);
	probe_update(&p->tick, value, now);
}

static void outer_edge(avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	probes_t *p = param;
	if (value)
		p->tick_is_outer = 1;
	if (value && p->trace->file)
		trace_event(p->trace, 'o', 0, 1);
	probe_update(&p->outer, value, p->avr->cycle);
}

static void stream_edge(avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	probes_t *p = param;
	if (p->trace->file)
		trace_event(p->trace, 'q', 0, value != 0);
}

static void entry_edge(avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	probes_t *p = param;
	probe_update(&p->entry, value, p->avr->cycle);
}

void probes_attach(probes_t *probes, avr_t *avr, trace_t *trace)
{
	memset(probes, 0, sizeof *probes);
	probes->avr = avr;
	probes->trace = trace;
	avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN0),
	                        tick_edge, probes);
	avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN1),
	                        outer_edge, probes);
	avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('C'), IOPORT_IRQ_PIN0),
	                        entry_edge, probes);
	avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ('C'), IOPORT_IRQ_PIN1),
	                        stream_edge, probes);
}
