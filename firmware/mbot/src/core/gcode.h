// Command execution (grbl's gcode.c): the commands of Appendix C, G0..G6, and the extensions
// '?' (status) and G7 (a streamed segment).  Every command is validated completely before
// anything changes: a rejected command moves no target and writes no EEPROM.
#pragma once
#include <stdint.h>

#include "errors.h"
#include "output.h"
#include "parser.h"
#include "state.h"
#include "storage.h"

namespace mbot {
namespace gcode {

// Execute one parsed command, writing its information lines (help, offsets, status) to `out`;
// the error (None: ok) and, for error:9, which joint and limit in `why`.
Error execute(State& s, Storage& storage, const Command& command, Output& out, Rejection& why);

// G6: the calibration offset of `joint` (0..5) [mdeg], persisted before it returns.
Error calibrate(State& s, Storage& storage, uint8_t joint, int32_t offset_mdeg, Rejection& why);

}  // namespace gcode
}  // namespace mbot
