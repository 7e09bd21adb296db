/* mbot_sim: the mbot firmware ELF on a simulated ATmega328P at 16 MHz (libsimavr 1.6).
 *
 *   mbot_sim [options] build/mbot.elf
 *
 * UART0 goes to stdin/stdout (default, deterministic) or to a pty (--pty) for pyserial.
 *   stdio: stdin is read one command at a time (up to ';' and the CR/LF after it, or up to a
 *          newline); after each, the simulation runs until the firmware has written a terminal
 *          reply (`ok` or `error:...`) or the line has been quiet for --quiet-ms of simulated
 *          time.  Replies appear on stdout; the run is a function of the input alone.  At the
 *          end of input it runs until quiet for --quiet-ms (or until --max-ms), then exits.
 *          A real-time byte followed by a newline ("!\n") is a chunk of its own, and so a
 *          pause of --quiet-ms.
 *   pty:   prints "PTY <path>" on stdout once the device exists, then runs until SIGTERM,
 *          SIGINT, or the end of its stdin (so that it never outlives the process that
 *          started it).  Host bytes are delivered at the line rate from the moment they are
 *          written; nothing is lost while no host has the pty open except what the firmware
 *          sends (as with real hardware, and pyserial flushes its input on open anyway).
 * Options:
 *   --eeprom FILE         load the EEPROM image from FILE (if it exists), save it on change
 *   --speed X             throttle to X times real time (1 = real time; default: as fast as
 *   --realtime              possible); --realtime is --speed 1
 *   --plant-file FILE     the drives of plant.h (Eq. (84), Table 5.1, Appendix A friction), from
 *                         the parameter file mbotlib.controller.sim.write_plant_file writes from data/
 *   --plant hold          the joints do not move (the default without --plant-file)
 *   --pose q1,...,q6      initial joint angles [deg] (default all 0)
 *   --sensor-offset o1,...,o6  sensor zero minus joint zero [deg] (what G6 calibrates)
 *   --sensor-fault J:KIND[:FROM_MS[:DURATION_MS]]  joint J (1..6) reads a fault from simulated
 *                         time FROM_MS (default 0), for DURATION_MS (default: for good):
 *                         parity | flag | disconnect (peripherals.h)
 *   --report FILE         at exit, write JSON: simulated time, UART, SPI and probe-pin counts
 *   --trace FILE          write every sampling instant (plant angles and speeds), sensor frame,
 *                         DAC update, sensor reset, outer period and stream state, with its
 *                         cycle (CSV; mbotlib.controller.sim reads it)
 *   --max-ms T            stop after T ms of simulated time
 *   --quiet-ms T          stdio mode quiet period [ms of simulated time] (default 20)
 * The probe pins are timed exactly in CPU cycles: PB0 (high from the sampling instant to the end
 * of each control tick), PB1 (the ticks that start an outer period), PC0 (from the timer
 * interrupt's entry to the sampling instant: the synchronising spin), PC1 (a streamed segment is
 * running). */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <math.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <avr_eeprom.h>
#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_elf.h>

#include "peripherals.h"
#include "plant.h"
#include "uart_bridge.h"

#define F_CPU 16000000u
#define EEPROM_BYTES 1024
#define POLL_CYCLES 16000u  /* host I/O every 1 ms of simulated time */

static volatile sig_atomic_t terminate;
static void on_signal(int sig) { (void)sig; terminate = 1; }

static void fail(const char *format, ...)
{
	va_list ap;
	va_start(ap, format);
	fputs("mbot_sim: ", stderr);
	vfprintf(stderr, format, ap);
	fputc('\n', stderr);
	va_end(ap);
	exit(2);
}

/* simavr's messages go to stderr, never into the UART stream on stdout. */
static void logger(avr_t *avr, const int level, const char *format, va_list ap)
{
	(void)avr;
	if (level <= LOG_WARNING)
		vfprintf(stderr, format, ap);
}

/* --- probe pins ------------------------------------------------------------------------- */
typedef struct {
	uint64_t count, sum, min, max;
} stats_t;

static void stats_add(stats_t *s, uint64_t value)
{
	s->min = s->count ? (value < s->min ? value : s->min) : value;
	s->max = value > s->max ? value : s->max;
	s->sum += value;
	s->count++;
}

typedef struct {
	uint64_t ticks;          /* rising edges */
	stats_t high, period;    /* high time, rise-to-rise period [cycles] */
	avr_cycle_count_t rise;
	int level;
} probe_t;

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

/* --- host side ------------------------------------------------------------------------- */
typedef struct {
	avr_t *avr;
	uart_bridge_t bridge;
	peripherals_t bus;
	plant_t plant;
	probe_t probe, outer_probe, entry_probe;
	stats_t outer_ticks, other_ticks;  /* tick high time, by whether PB1 rose in the tick */
	int tick_is_outer;
	FILE *trace;
	int out_fd;             /* stdout (stdio) or the pty master */
	uint8_t out[1 << 16];
	size_t out_len;
	char line[256];          /* the current output line, to spot terminal replies */
	size_t line_len;
	int terminal_seen;
	uint8_t eeprom_saved[EEPROM_BYTES];
	const char *eeprom_path;
} sim_t;

static sim_t sim;
static uint64_t prof[16384];
static int prof_on;

static void trace_tick(avr_cycle_count_t now)
{
	plant_advance(&sim.plant, (double)now / F_CPU);
	fprintf(sim.trace, "t,%llu", (unsigned long long)now);
	for (int j = 0; j < PLANT_JOINTS; j++)
		fprintf(sim.trace, ",%.17g", sim.plant.angle[j]);
	for (int j = 0; j < PLANT_JOINTS; j++)
		fprintf(sim.trace, ",%.17g", plant_speed(&sim.plant, j));
	fputc('\n', sim.trace);
}

static void on_bus_event(void *context, char kind, int channel, unsigned value)
{
	(void)context;
	fprintf(sim.trace, "%c,%llu,%d,%u\n", kind, (unsigned long long)sim.avr->cycle, channel, value);
}

static void tick_probe_edge(avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	(void)param;
	const avr_cycle_count_t now = sim.avr->cycle;
	if (!value && sim.probe.level && sim.probe.ticks) {
		stats_add(sim.tick_is_outer ? &sim.outer_ticks : &sim.other_ticks, now - sim.probe.rise);
		sim.tick_is_outer = 0;
	}
	if (value && !sim.probe.level && sim.trace)
		trace_tick(now);
	probe_update(&sim.probe, value, now);
}

static void outer_probe_edge(avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	(void)param;
	if (value)
		sim.tick_is_outer = 1;
	if (value && sim.trace)
		on_bus_event(NULL, 'o', 0, 1);
	probe_update(&sim.outer_probe, value, sim.avr->cycle);
}

static void stream_probe_edge(avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	(void)param;
	if (sim.trace)
		on_bus_event(NULL, 'q', 0, value != 0);
}

static void entry_probe_edge(avr_irq_t *irq, uint32_t value, void *param)
{
	(void)irq;
	(void)param;
	probe_update(&sim.entry_probe, value, sim.avr->cycle);
}

static void on_uart_output(void *context, uint8_t byte)
{
	sim_t *s = context;
	if (s->out_len < sizeof s->out)
		s->out[s->out_len++] = byte;
	if (byte == '\n') {
		s->line[s->line_len] = 0;
		if (s->line_len && s->line[s->line_len - 1] == '\r')
			s->line[--s->line_len] = 0;
		if (strcmp(s->line, "ok") == 0 || strncmp(s->line, "error:", 6) == 0)
			s->terminal_seen = 1;
		s->line_len = 0;
	} else if (s->line_len < sizeof s->line - 1) {
		s->line[s->line_len++] = (char)byte;
	}
}

static void flush_output(sim_t *s)
{
	size_t done = 0;
	while (done < s->out_len) {
		const ssize_t n = write(s->out_fd, s->out + done, s->out_len - done);
		if (n < 0 && errno == EINTR)
			continue;
		if (n <= 0)
			break;  /* pty: nobody reading and the buffer is full; the bytes are lost */
		done += (size_t)n;
	}
	s->out_len = 0;
}

/* --- EEPROM ----------------------------------------------------------------------------- */
static void eeprom_read(avr_t *avr, uint8_t *bytes)
{
	avr_eeprom_desc_t desc = {.ee = bytes, .offset = 0, .size = EEPROM_BYTES};
	avr_ioctl(avr, AVR_IOCTL_EEPROM_GET, &desc);
}

static void eeprom_load(sim_t *s)
{
	uint8_t bytes[EEPROM_BYTES];
	memset(bytes, 0xff, sizeof bytes);  /* an erased EEPROM */
	FILE *f = fopen(s->eeprom_path, "rb");
	if (f) {
		const size_t n = fread(bytes, 1, sizeof bytes, f);
		fclose(f);
		if (n != sizeof bytes)
			fail("%s: expected %d bytes, found %zu", s->eeprom_path, EEPROM_BYTES, n);
	}
	avr_eeprom_desc_t desc = {.ee = bytes, .offset = 0, .size = EEPROM_BYTES};
	avr_ioctl(s->avr, AVR_IOCTL_EEPROM_SET, &desc);
	memcpy(s->eeprom_saved, bytes, sizeof bytes);
}

static void eeprom_save_if_changed(sim_t *s)
{
	if (!s->eeprom_path)
		return;
	uint8_t bytes[EEPROM_BYTES];
	eeprom_read(s->avr, bytes);
	if (memcmp(bytes, s->eeprom_saved, sizeof bytes) == 0)
		return;
	char temporary[4096];
	snprintf(temporary, sizeof temporary, "%s.tmp", s->eeprom_path);
	FILE *f = fopen(temporary, "wb");
	if (!f || fwrite(bytes, 1, sizeof bytes, f) != sizeof bytes || fclose(f) != 0)
		fail("cannot write %s: %s", temporary, strerror(errno));
	if (rename(temporary, s->eeprom_path) != 0)
		fail("cannot rename %s: %s", temporary, strerror(errno));
	memcpy(s->eeprom_saved, bytes, sizeof bytes);
}

/* --- options ---------------------------------------------------------------------------- */
static void parse_list(const char *text, double out[PLANT_JOINTS], const char *what)
{
	char *end;
	for (int j = 0; j < PLANT_JOINTS; j++) {
		out[j] = strtod(text, &end);
		if (end == text || !isfinite(out[j]) || (j < PLANT_JOINTS - 1 && *end != ','))
			fail("%s: expected %d comma-separated numbers, got '%s'", what, PLANT_JOINTS, text);
		text = end + 1;
	}
	if (*end)
		fail("%s: trailing text '%s'", what, end);
}

static void parse_fault(const char *text)
{
	int joint = 0;
	char kind[32] = "";
	double from_ms = 0, duration_ms = -1;
	if (sscanf(text, "%d:%31[a-z]:%lf:%lf", &joint, kind, &from_ms, &duration_ms) < 2 || joint < 1 ||
	    joint > 6 || !isfinite(from_ms) || from_ms < 0 || !isfinite(duration_ms))
		fail("--sensor-fault: expected J:KIND[:FROM_MS[:DURATION_MS]], got '%s'", text);
	sensor_fault_t fault = !strcmp(kind, "parity") ? FAULT_PARITY
	                       : !strcmp(kind, "flag") ? FAULT_ERROR_FLAG
	                       : !strcmp(kind, "disconnect") ? FAULT_DISCONNECTED : FAULT_NONE;
	if (fault == FAULT_NONE)
		fail("--sensor-fault: kind must be parity, flag or disconnect, got '%s'", kind);
	fault_window_t *w = &sim.bus.fault[joint - 1];
	w->kind = fault;
	w->from_s = from_ms / 1000.0;
	w->until_s = duration_ms < 0 ? INFINITY : (from_ms + duration_ms) / 1000.0;
}

static void write_stats(FILE *f, const char *name, const stats_t *s, const char *end)
{
	fprintf(f, "\"%s\": {\"count\": %llu, \"min\": %llu, \"mean\": %.3f, \"max\": %llu}%s", name,
	        (unsigned long long)s->count, (unsigned long long)s->min,
	        s->count ? (double)s->sum / s->count : 0.0, (unsigned long long)s->max, end);
}

static void write_report(const char *path)
{
	FILE *f = fopen(path, "w");
	if (!f)
		fail("cannot write %s: %s", path, strerror(errno));
	const probe_t *p = &sim.probe;
	const avr_t *avr = sim.avr;
	fprintf(f, "{\n  \"f_cpu\": %u,\n  \"cycles\": %llu,\n  \"simulated_s\": %.6f,\n", F_CPU,
	        (unsigned long long)avr->cycle, (double)avr->cycle / F_CPU);
	/* the bit rate the firmware configured: F_CPU / (8 or 16 x (UBRR + 1)) */
	avr_uart_t *uart = sim.bridge.uart;
	const unsigned ubrr = avr_regbit_get(sim.avr, uart->ubrrl) | avr_regbit_get(sim.avr, uart->ubrrh) << 8;
	const double baud = (double)F_CPU / ((avr_regbit_get(sim.avr, uart->u2x) ? 8.0 : 16.0) * (ubrr + 1));
	fprintf(f, "  \"uart\": {\"baud\": %.3f, \"ubrr\": %u, \"rx_bytes\": %llu, \"tx_bytes\": %llu, "
	           "\"rx_overruns\": %llu},\n", baud, ubrr,
	        (unsigned long long)sim.bridge.rx_bytes, (unsigned long long)sim.bridge.tx_bytes,
	        (unsigned long long)sim.bridge.rx_overruns);
	fprintf(f, "  \"spi\": {\"sensor_frames\": %llu, \"dac_writes\": %llu, \"conflicts\": %llu},\n",
	        (unsigned long long)sim.bus.sensor_frames, (unsigned long long)sim.bus.dac_writes,
	        (unsigned long long)sim.bus.bus_conflicts);
	fprintf(f, "  \"probe\": {\"ticks\": %llu, ", (unsigned long long)p->high.count);
	write_stats(f, "high_cycles", &p->high, ", ");
	write_stats(f, "period_cycles", &p->period, ",\n            ");
	write_stats(f, "outer_tick_cycles", &sim.outer_ticks, ", ");
	write_stats(f, "other_tick_cycles", &sim.other_ticks, ",\n            ");
	write_stats(f, "outer_period_cycles", &sim.outer_probe.period, ", ");
	write_stats(f, "spin_cycles", &sim.entry_probe.high, "},\n");
	fprintf(f, "  \"sensors\": {\"faulty_frames\": [");
	for (int j = 0; j < PLANT_JOINTS; j++)
		fprintf(f, "%s%llu", j ? ", " : "", (unsigned long long)sim.bus.faulty_frames[j]);
	fprintf(f, "], \"clear_commands\": [");
	for (int j = 0; j < PLANT_JOINTS; j++)
		fprintf(f, "%s%llu", j ? ", " : "", (unsigned long long)sim.bus.clear_commands[j]);
	fprintf(f, "]},\n");
	fprintf(f, "  \"plant\": \"%s\", \"plant_step_s\": %.9g,\n",
	        sim.plant.kind == PLANT_DRIVE ? "drive" : "hold", sim.plant.step);
	fprintf(f, "  \"joints_deg\": [");
	for (int j = 0; j < PLANT_JOINTS; j++)
		fprintf(f, "%s%.6f", j ? ", " : "", sim.plant.angle[j] * 180.0 / M_PI);
	fprintf(f, "]\n}\n");
	fclose(f);
}

/* --- main loop -------------------------------------------------------------------------- */
typedef struct {
	double speed;
	avr_cycle_count_t max_cycles;
	struct timespec start;
} pace_t;

static double wall_seconds(const struct timespec *start)
{
	struct timespec now;
	clock_gettime(CLOCK_MONOTONIC, &now);
	return (now.tv_sec - start->tv_sec) + (now.tv_nsec - start->tv_nsec) * 1e-9;
}

/* Run for `cycles` (or until stopped); false when the simulation has ended. */
static int run_cycles(pace_t *pace, avr_cycle_count_t cycles)
{
	const avr_cycle_count_t until = sim.avr->cycle + cycles;
	while (sim.avr->cycle < until) {
		const avr_flashaddr_t pc = sim.avr->pc;
		const avr_cycle_count_t c0 = sim.avr->cycle;
		const int state = avr_run(sim.avr);
		if (prof_on && sim.probe.level) prof[pc / 2] += sim.avr->cycle - c0;
		if (state == cpu_Done || state == cpu_Crashed) {
			fprintf(stderr, "mbot_sim: the MCU %s at cycle %llu\n",
			        state == cpu_Done ? "stopped" : "crashed",
			        (unsigned long long)sim.avr->cycle);
			return 0;
		}
	}
	if (terminate || (pace->max_cycles && sim.avr->cycle >= pace->max_cycles))
		return 0;
	if (pace->speed > 0) {
		const double ahead = (double)sim.avr->cycle / F_CPU / pace->speed - wall_seconds(&pace->start);
		if (ahead > 0.001)
			usleep((useconds_t)(ahead * 1e6));
	}
	return 1;
}

static int read_command(FILE *in, uint8_t *buffer, size_t capacity, size_t *length)
{
	*length = 0;
	int c;
	while ((c = fgetc(in)) != EOF) {
		buffer[(*length)++] = (uint8_t)c;
		if (c == '\n' || *length == capacity)
			return 1;
		if (c == ';') {  /* take the line end that follows, if any */
			while ((c = fgetc(in)) == '\r' || c == '\n')
				if (*length < capacity)
					buffer[(*length)++] = (uint8_t)c;
			if (c != EOF)
				ungetc(c, in);
			return 1;
		}
	}
	return *length > 0;
}

static void run_stdio(pace_t *pace, avr_cycle_count_t quiet_cycles)
{
	static uint8_t command[4096];
	size_t length;
	int more = 1;
	while (more) {
		more = read_command(stdin, command, sizeof command, &length);
		sim.terminal_seen = 0;  /* (at the end of input: run until quiet) */
		if (length)
			uart_bridge_send(&sim.bridge, command, length);
		for (;;) {  /* until a reply, or quiet after the input went out */
			if (!run_cycles(pace, POLL_CYCLES))
				return;
			flush_output(&sim);
			eeprom_save_if_changed(&sim);
			if (uart_bridge_queued(&sim.bridge))
				continue;
			const avr_cycle_count_t last = sim.bridge.last_tx_cycle > sim.bridge.last_rx_cycle
			                                       ? sim.bridge.last_tx_cycle : sim.bridge.last_rx_cycle;
			if (sim.terminal_seen && !(sim.bridge.uart->tx_cnt))
				break;
			if (sim.avr->cycle - last >= quiet_cycles)
				break;
		}
	}
}

static void run_pty(pace_t *pace, const char *path)
{
	struct pollfd fds[2] = {{.fd = sim.out_fd, .events = POLLIN}, {.fd = STDIN_FILENO, .events = POLLIN}};
	int watch_stdin = 1;
	uint8_t buffer[4096];
	printf("PTY %s\n", path);
	fflush(stdout);
	while (run_cycles(pace, POLL_CYCLES)) {
		flush_output(&sim);
		eeprom_save_if_changed(&sim);
		if (poll(fds, watch_stdin ? 2 : 1, 0) <= 0)
			continue;
		if (fds[0].revents & POLLIN) {
			const ssize_t n = read(sim.out_fd, buffer, sizeof buffer);
			if (n > 0)
				uart_bridge_send(&sim.bridge, buffer, (size_t)n);
		}
		if (watch_stdin && (fds[1].revents & (POLLIN | POLLHUP))) {
			const ssize_t n = read(STDIN_FILENO, buffer, sizeof buffer);
			if (n == 0)
				break;  /* our parent is gone */
			if (n < 0)
				watch_stdin = 0;
		}
	}
}

int main(int argc, char **argv)
{
	static const struct option options[] = {
		{"pty", no_argument, 0, 'p'},          {"eeprom", required_argument, 0, 'e'},
		{"speed", required_argument, 0, 's'},  {"realtime", no_argument, 0, 'r'},
		{"plant", required_argument, 0, 'k'},  {"pose", required_argument, 0, 'q'},
		{"sensor-offset", required_argument, 0, 'o'}, {"sensor-fault", required_argument, 0, 'f'},
		{"report", required_argument, 0, 'R'}, {"max-ms", required_argument, 0, 'm'},
		{"quiet-ms", required_argument, 0, 'Q'}, {"plant-file", required_argument, 0, 'P'},
		{"trace", required_argument, 0, 'T'}, {0, 0, 0, 0}};
	int use_pty = 0;
	pace_t pace = {0};
	double pose[PLANT_JOINTS] = {0}, offsets[PLANT_JOINTS] = {0}, quiet_ms = 20;
	const char *plant_file = NULL, *trace_path = NULL, *report = NULL;
	int hold = 0;
	memset(&sim, 0, sizeof sim);
	int option;
	while ((option = getopt_long(argc, argv, "", options, NULL)) != -1) {
		switch (option) {
		case 'p': use_pty = 1; break;
		case 'e': sim.eeprom_path = optarg; break;
		case 's': pace.speed = atof(optarg); break;
		case 'r': pace.speed = 1.0; break;
		case 'k':
			if (strcmp(optarg, "hold"))
				fail("--plant: only 'hold' (the drives come with --plant-file), got '%s'", optarg);
			hold = 1;
			break;
		case 'P': plant_file = optarg; break;
		case 'T': trace_path = optarg; break;
		case 'q': parse_list(optarg, pose, "--pose"); break;
		case 'o': parse_list(optarg, offsets, "--sensor-offset"); break;
		case 'f': parse_fault(optarg); break;
		case 'R': report = optarg; break;
		case 'm': pace.max_cycles = (avr_cycle_count_t)(atof(optarg) * F_CPU / 1000.0); break;
		case 'Q': quiet_ms = atof(optarg); break;
		default: fail("usage: mbot_sim [options] firmware.elf (see the header of mbot_sim.c)");
		}
	}
	if (optind != argc - 1)
		fail("usage: mbot_sim [options] firmware.elf");

	/* Our own stdout carries the UART (stdio) or the PTY line; simavr's printf()s go to stderr. */
	const int stdout_fd = dup(STDOUT_FILENO);
	if (!use_pty)
		dup2(STDERR_FILENO, STDOUT_FILENO);
	avr_global_logger_set(logger);

	elf_firmware_t firmware;
	memset(&firmware, 0, sizeof firmware);
	if (elf_read_firmware(argv[optind], &firmware) != 0)
		fail("cannot read %s", argv[optind]);
	sim.avr = avr_make_mcu_by_name("atmega328p");
	if (!sim.avr)
		fail("simavr has no atmega328p");
	avr_init(sim.avr);
	avr_load_firmware(sim.avr, &firmware);
	sim.avr->frequency = F_CPU;
	sim.avr->log = LOG_WARNING;

	for (int j = 0; j < PLANT_JOINTS; j++) {
		pose[j] *= M_PI / 180.0;
		sim.bus.sensor_offset_rad[j] = offsets[j] * M_PI / 180.0;
	}
	if (plant_file && hold)
		fail("--plant hold and --plant-file exclude each other");
	if (plant_file) {
		char error[512];
		if (plant_init_drive(&sim.plant, plant_file, pose, error, sizeof error) != 0)
			fail("%s", error);
	} else {
		plant_init_hold(&sim.plant, pose);
	}
	if (trace_path) {
		sim.trace = fopen(trace_path, "w");
		if (!sim.trace)
			fail("cannot write %s: %s", trace_path, strerror(errno));
		fprintf(sim.trace, "# mbot_sim trace: t,cycle,theta1..6 [rad],omega1..6 [rad/s] | "
		                   "s,cycle,joint,frame | d,cycle,channel,code | r,cycle,joint,command | "
		                   "o,cycle,0,1 (outer period) | q,cycle,0,level (stream running)\n");
		sim.bus.event = on_bus_event;
	}
	if (peripherals_attach(&sim.bus, sim.avr, &sim.plant) != 0)
		fail("no SPI on the simulated MCU");
	if (uart_bridge_attach(&sim.bridge, sim.avr, on_uart_output, &sim) != 0)
		fail("no UART0 on the simulated MCU");
	avr_irq_register_notify(avr_io_getirq(sim.avr, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN0),
	                        tick_probe_edge, NULL);
	avr_irq_register_notify(avr_io_getirq(sim.avr, AVR_IOCTL_IOPORT_GETIRQ('B'), IOPORT_IRQ_PIN1),
	                        outer_probe_edge, NULL);
	avr_irq_register_notify(avr_io_getirq(sim.avr, AVR_IOCTL_IOPORT_GETIRQ('C'), IOPORT_IRQ_PIN0),
	                        entry_probe_edge, NULL);
	avr_irq_register_notify(avr_io_getirq(sim.avr, AVR_IOCTL_IOPORT_GETIRQ('C'), IOPORT_IRQ_PIN1),
	                        stream_probe_edge, NULL);
	if (sim.eeprom_path)
		eeprom_load(&sim);

	struct sigaction action = {.sa_handler = on_signal};
	sigaction(SIGTERM, &action, NULL);
	sigaction(SIGINT, &action, NULL);
	sigaction(SIGHUP, &action, NULL);
	signal(SIGPIPE, SIG_IGN);
	clock_gettime(CLOCK_MONOTONIC, &pace.start);
	prof_on = getenv("MBOT_PROFILE") != NULL;

	if (use_pty) {
		int master, slave;
		char path[256];
		if (openpty(&master, &slave, path, NULL, NULL) != 0)
			fail("openpty: %s", strerror(errno));
		struct termios raw;
		tcgetattr(slave, &raw);
		cfmakeraw(&raw);  /* no echo, no line editing, no XON/XOFF on the host side either */
		tcsetattr(slave, TCSANOW, &raw);
		/* The slave stays open here, so that the master never sees a hang-up between clients. */
		fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
		sim.out_fd = master;
		dup2(stdout_fd, STDOUT_FILENO);
		run_pty(&pace, path);
		close(slave);
	} else {
		sim.out_fd = stdout_fd;
		run_stdio(&pace, (avr_cycle_count_t)(quiet_ms * F_CPU / 1000.0));
	}
	flush_output(&sim);
	eeprom_save_if_changed(&sim);
	if (report)
		write_report(report);
	if (prof_on) { FILE *f = fopen("/tmp/profdir/prof.txt", "w"); for (int i = 0; i < 16384; i++) if (prof[i]) fprintf(f, "%x %llu\n", i * 2, (unsigned long long)prof[i]); fclose(f); }
	return 0;
}
