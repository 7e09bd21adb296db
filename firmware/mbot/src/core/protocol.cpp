#include "protocol.h"

#include "critical.h"
#include "gcode.h"
#include "receive_buffer.h"
#include "report.h"
#include "stepper.h"

namespace mbot {
namespace protocol {

void begin(State& s, Storage& storage) {
  const bool valid = load_calibration(storage, s.calibration);
  CriticalSection guard;
  for (uint8_t j = 0; j < kJoints; ++j) {
    s.joint[j].step.offset = mdeg_to_sub_counts(s.calibration.offset_mdeg[j]);
    stepper::set_limit_window(s.joint[j]);
  }
  s.flags = valid ? 0 : kFlagCalibrationDefault;
}

bool realtime(State& s, uint8_t byte) {
  switch (byte) {
    case kStopByte:
      s.stop_latched = 1;
      s.stop_request = kStopBrake;
      return true;
    case kResumeByte:
      s.stop_latched = 0;
      return true;
    case kResetByte:
      s.stop_latched = 0;
      s.reset_request = 1;
      return true;
    default:
      return false;
  }
}

void execute_line(State& s, Storage& storage, const Line& line, Output& out) {
  Error error = line.error;
  Command command;
  Rejection why;
  if (error == Error::None) error = parse_command(line.text, line.length, command);
  if (error == Error::None) error = gcode::execute(s, storage, command, out, why);
  report::reply(out, error, why, s.limits);
}

void receive(State& s, Storage& storage, LineReader& reader, int16_t marked_byte, Output& out) {
  if (marked_byte & ReceiveBuffer::kResetBefore) reader.reset();
  if (marked_byte & ReceiveBuffer::kLostBefore) {
    reader.mark_overflow();
    s.input_overflow = 1;
  }
  Line line;
  if (reader.feed(static_cast<uint8_t>(marked_byte), line)) execute_line(s, storage, line, out);
}

}  // namespace protocol
}  // namespace mbot
