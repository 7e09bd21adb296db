/* What the parts of the harness share: the simulated clock and the one way to give up. */
#ifndef MBOT_SIM_HARNESS_H
#define MBOT_SIM_HARNESS_H

#define F_CPU 16000000u

/* Print "mbot_sim: <message>" on stderr and exit with status 2. */
void fail(const char *format, ...) __attribute__((noreturn, format(printf, 1, 2)));

#endif
