/* --eeprom: the MCU's EEPROM kept in a file across runs.  A change is written (to a temporary
 * file, synced, renamed over the old one) before the harness forwards the firmware's next
 * output, so that an `ok` the host reads means the EEPROM file holds the change, and a kill at
 * any instant leaves the old image or the new one, never a torn one. */
#ifndef MBOT_SIM_EEPROM_FILE_H
#define MBOT_SIM_EEPROM_FILE_H

#include <stdint.h>

#include <sim_avr.h>

#define EEPROM_BYTES 1024  /* the ATmega328P's */

typedef struct {
	avr_t *avr;
	const char *path;  /* NULL: no file, the EEPROM starts erased and is forgotten */
	uint8_t saved[EEPROM_BYTES];
} eeprom_file_t;

/* Load `path` into the MCU's EEPROM (an erased one if the file does not exist). */
void eeprom_file_load(eeprom_file_t *file, avr_t *avr, const char *path);
void eeprom_file_save_if_changed(eeprom_file_t *file);

#endif
