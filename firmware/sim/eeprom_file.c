#include "eeprom_file.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <avr_eeprom.h>

#include "harness.h"

void eeprom_file_load(eeprom_file_t *file, avr_t *avr, const char *path)
{
	file->avr = avr;
	file->path = path;
	uint8_t bytes[EEPROM_BYTES];
	memset(bytes, 0xff, sizeof bytes);  /* an erased EEPROM */
	FILE *f = path ? fopen(path, "rb") : NULL;
	if (f) {
		const size_t n = fread(bytes, 1, sizeof bytes, f);
		const int extra = fgetc(f) != EOF;
		fclose(f);
		if (n != sizeof bytes || extra)
			fail("%s: expected an EEPROM image of %d bytes", path, EEPROM_BYTES);
	}
	avr_eeprom_desc_t desc = {.ee = bytes, .offset = 0, .size = EEPROM_BYTES};
	avr_ioctl(avr, AVR_IOCTL_EEPROM_SET, &desc);
	memcpy(file->saved, bytes, sizeof bytes);
}

void eeprom_file_save_if_changed(eeprom_file_t *file)
{
	if (!file->path)
		return;
	uint8_t bytes[EEPROM_BYTES];
	avr_eeprom_desc_t desc = {.ee = bytes, .offset = 0, .size = EEPROM_BYTES};
	avr_ioctl(file->avr, AVR_IOCTL_EEPROM_GET, &desc);
	if (memcmp(bytes, file->saved, sizeof bytes) == 0)
		return;
	char temporary[4096];
	snprintf(temporary, sizeof temporary, "%s.tmp", file->path);
	FILE *f = fopen(temporary, "wb");
	if (!f || fwrite(bytes, 1, sizeof bytes, f) != sizeof bytes || fflush(f) != 0 ||
	    fsync(fileno(f)) != 0 || fclose(f) != 0)
		fail("cannot write %s: %s", temporary, strerror(errno));
	if (rename(temporary, file->path) != 0)
		fail("cannot rename %s: %s", temporary, strerror(errno));
	memcpy(file->saved, bytes, sizeof bytes);
}
