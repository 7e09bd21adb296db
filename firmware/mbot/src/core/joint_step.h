// One joint of the control tick: the sensor frame checked (§5.4), the velocity estimate of
// §5.4, on outer-loop ticks Eq. (102) with the feed-forward, then Eq. (101) and the DAC code.
// JointStep::run is the reference (C++, host-tested against the floating-point equations); on
// the AVR the tick runs the same arithmetic hand-scheduled in hal/joint_step.S (declared, with
// the layout it relies on, in hal/joint_step.h; GCC needs about twice the cycles for the C++),
// checked bit for bit against this reference on the simulated MCU (tests/avr_joint_check.cpp).
#pragma once
#include <stdint.h>

#include "controller.h"
#include "sensor_frame.h"
#include "velocity.h"

namespace mbot {

constexpr uint16_t kBadFrame = 0xFFFF;

struct JointStep {
  VelocityEstimator estimator;
  LagCompensator lag;
  int16_t velocity = 0;            // the estimate [units]
  int16_t velocity_reference = 0;  // from the outer loop [units]
  int32_t offset = 0;              // calibration [sub-counts]
  int32_t target = 0;              // the position reference [Q8 sub-counts: 1/256 of one]
  int16_t feedforward = 0;         // of the running streamed segment [units]
#if MBOT_FRICTION_COMPENSATION_Q11
  int8_t friction_sign = 0;        // the sign of the friction share in lag.output_ (controller.h)
#endif

  // The measured joint angle [sub-counts] at `counts`: sensor angle minus the offset.
  int32_t position(uint16_t counts) const {
    return wrap_sub_counts(int32_t(counts) * kSubCountsPerCount - offset);
  }
  int32_t position() const { return position(estimator.previous_); }  // at the last good frame
  int32_t target_sub_counts() const { return (target + 128) >> 8; }   // rounded

  // The friction feed-forward's share is taken out of the integrator with it (a reset).
  void clear_friction() {
#if MBOT_FRICTION_COMPENSATION_Q11
    friction_sign = 0;
#endif
  }

  // -> the DAC code, with bit 15 set when the drive command is at the supply limit; or
  // kBadFrame, changing nothing, when the frame is not a valid reading.
  uint16_t run(uint16_t frame, bool outer) {
    if (frame_status(frame) != SensorStatus::Ok) return kBadFrame;
    const uint16_t counts = frame_counts(frame);
    velocity = estimator.update(counts);
    // The ranges of coefficients.h keep both sums within int16 (no saturation needed).
    if (outer) {
      velocity_reference =
          static_cast<int16_t>(position_control(target_sub_counts() - position(counts)) + feedforward);
#if MBOT_FRICTION_COMPENSATION_Q11
      const int8_t now = sign(velocity_reference);
      lag.output_ += friction_step(friction_sign, now);
      friction_sign = now;
#endif
    }
    bool saturated = false;
    const int32_t command = lag.update(static_cast<int16_t>(velocity_reference - velocity), saturated);
    return static_cast<uint16_t>(drive_to_dac(command) | (saturated ? 0x8000u : 0u));
  }
};


}  // namespace mbot
