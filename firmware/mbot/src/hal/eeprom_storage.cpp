#include "eeprom_storage.h"

#include <avr/eeprom.h>

void EepromStorage::read(uint16_t address, uint8_t* data, uint8_t length) {
  eeprom_read_block(data, reinterpret_cast<const void*>(address), length);
}

void EepromStorage::write(uint16_t address, const uint8_t* data, uint8_t length) {
  eeprom_update_block(data, reinterpret_cast<void*>(address), length);  // writes changed bytes only
  eeprom_busy_wait();  // the last byte's write takes 3.4 ms: persisted only when it is done
}
