// One joint of the control tick: the sensor frame checked (§5.4), the velocity estimate of
// §5.4, on outer-loop ticks Eq. (102) with the feed-forward, then Eq. (101) and the DAC code.
// JointStep::run is the reference (C++, host-tested against the floating-point equations); on
// the AVR the tick runs the same arithmetic hand-scheduled in hal/joint_step.S (GCC needs about
// twice the cycles for the C++), checked bit for bit against this reference on the simulated
// MCU (tests/avr_joint_check.cpp).
#pragma once
#include <stddef.h>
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

  // The measured joint angle [sub-counts] at `counts`: sensor angle minus the offset.
  int32_t position(uint16_t counts) const {
    return wrap_sub_counts(int32_t(counts) * kSubCountsPerCount - offset);
  }
  int32_t position() const { return position(estimator.previous_); }  // at the last good frame
  int32_t target_sub_counts() const { return (target + 128) >> 8; }   // rounded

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
    }
    bool saturated = false;
    const int32_t command = lag.update(static_cast<int16_t>(velocity_reference - velocity), saturated);
    return static_cast<uint16_t>(drive_to_dac(command) | (saturated ? 0x8000u : 0u));
  }
};

// The layout hal/joint_step.S relies on (AVR: no padding).
constexpr uint8_t kStepPrevious = 0, kStepLowPass = 2, kStepWindow = 4, kStepSum = 12, kStepNext = 14,
                  kStepError = 15, kStepOutput = 17, kStepCarry = 21, kStepVelocity = 22,
                  kStepVelocityReference = 24, kStepOffset = 26, kStepTarget = 30, kStepFeedforward = 34,
                  kStepSize = 36;
#ifdef __AVR__
static_assert(offsetof(JointStep, estimator) + offsetof(VelocityEstimator, previous_) == kStepPrevious &&
                  offsetof(VelocityEstimator, low_pass_) == kStepLowPass &&
                  offsetof(VelocityEstimator, window_) == kStepWindow &&
                  offsetof(VelocityEstimator, sum_) == kStepSum &&
                  offsetof(VelocityEstimator, next_) == kStepNext &&
                  offsetof(JointStep, lag) + offsetof(LagCompensator, error_) == kStepError &&
                  offsetof(JointStep, lag) + offsetof(LagCompensator, output_) == kStepOutput &&
                  offsetof(JointStep, lag) + offsetof(LagCompensator, carry_) == kStepCarry &&
                  offsetof(JointStep, velocity) == kStepVelocity &&
                  offsetof(JointStep, velocity_reference) == kStepVelocityReference &&
                  offsetof(JointStep, offset) == kStepOffset && offsetof(JointStep, target) == kStepTarget &&
                  offsetof(JointStep, feedforward) == kStepFeedforward && sizeof(JointStep) == kStepSize,
              "hal/joint_step.S assumes this layout");
static_assert(kInnerGainFixed == MBOT_INNER_GAIN_FIXED && kInnerDeltaShift == MBOT_INNER_DELTA_SHIFT && kInnerZeroComplementQ16 == MBOT_INNER_ZERO_COMPLEMENT_Q16 &&
                  kInnerPoleComplementQ23 == MBOT_INNER_POLE_COMPLEMENT_Q23 &&
                  kOuterGainQ16 == MBOT_OUTER_GAIN_Q16 &&
                  kVelocityLowPassShift == MBOT_VELOCITY_LOW_PASS_SHIFT &&
                  kVelocityAverageShift == MBOT_VELOCITY_AVERAGE_SHIFT &&
                  kInnerDeltaLimitQ8 == (kInnerDeltaShift ? 524272 : 16383) && kDriveLimit == 4194176 && kVelocityCountsLimit == 63 &&
                  kPositionErrorLimit == 131071 && kSubCountsPerTurn == 4194304,
              "hal/joint_step.S uses these constants (the gains through controller_gains.h)");
extern "C" uint16_t mbot_joint_step(JointStep* step, uint16_t frame, uint8_t outer);
// The six sensor frames (PD2..PD7 chip selects, see hal/joint_step.S).
extern "C" void mbot_read_sensors(uint16_t* frames);
// All six joints and their DAC words (see hal/joint_step.S): -> bad frames | saturated << 15.
extern "C" uint16_t mbot_run_joints(JointStep* first, const uint16_t* frames, uint8_t fast, uint8_t outer,
                                    uint8_t stride);
#endif

// What the tick runs: the assembly on the AVR, the reference elsewhere.
inline uint16_t run_joint_step(JointStep& step, uint16_t frame, bool outer) {
#ifdef __AVR__
  return mbot_joint_step(&step, frame, outer);
#else
  return step.run(frame, outer);
#endif
}

}  // namespace mbot
