// Joint velocity from sampled positions, §5.4: "Velocity is calculated by differentiating time
// sampled position information ... a low pass filter and a moving average filter are used".
#pragma once
#include <stdint.h>

#include "coefficients.h"

namespace mbot {

// Wrap an angle in sub-counts into [-half a turn, half a turn) (sign-extend the low 22 bits).
inline int32_t wrap_sub_counts(int32_t angle) {
  angle &= kSubCountsPerTurn - 1;
  return angle >= kSubCountsPerTurn / 2 ? angle - kSubCountsPerTurn : angle;
}

// On the raw sensor counts (the calibration offset is a constant and drops out of the
// difference), in 16-bit arithmetic; velocity out in sub-counts per 800 us tick.  The first
// difference is clamped to +-kVelocityCountsLimit counts per tick (30 rad/s: far beyond the
// drives), so that every sum below fits an int16.  Filters: y += (x - y) /
// 2^kVelocityLowPassShift, then the mean of the last kVelocityAverageLength values of y (summed
// as y / 2^kVelocityAverageShift); both divisions round to nearest (half up), so that the
// estimate has no bias.
struct VelocityEstimator {
  void reset(uint16_t counts) {
    previous_ = counts;
    low_pass_ = 0;
    for (int16_t& sample : window_) sample = 0;
    sum_ = 0;
    next_ = 0;
  }
  int16_t update(uint16_t counts) {
    // the difference modulo one turn, as a signed 14-bit number
    const int16_t turns = static_cast<int16_t>(static_cast<uint16_t>(counts - previous_) << (16 - kSensorBits));
    int16_t moved = static_cast<int16_t>(turns >> (16 - kSensorBits));
    previous_ = counts;
    if (moved > kVelocityCountsLimit) moved = kVelocityCountsLimit;
    if (moved < -kVelocityCountsLimit) moved = -kVelocityCountsLimit;
    const int16_t difference = static_cast<int16_t>(moved * 256);  // x kSubCountsPerCount
    // (shift 0: y = x; the rounding term (2^shift) / 2 is then 0)
    low_pass_ = static_cast<int16_t>(
        low_pass_ + ((difference - low_pass_ + ((1 << kVelocityLowPassShift) >> 1)) >> kVelocityLowPassShift));
    const int16_t share =
        static_cast<int16_t>((low_pass_ + ((1 << kVelocityAverageShift) >> 1)) >> kVelocityAverageShift);
    sum_ = static_cast<int16_t>(sum_ + share - window_[next_]);
    window_[next_] = share;
    next_ = static_cast<uint8_t>((next_ + 1) & (kVelocityAverageLength - 1));
    return sum_;
  }

  // The state (public: joint_step.S reads it at the offsets asserted in hal/joint_step.h).
  uint16_t previous_ = 0;
  int16_t low_pass_ = 0;
  int16_t window_[kVelocityWindowSlots] = {};    // y / 2^kVelocityAverageShift
  int16_t sum_ = 0;                              // of window_
  uint8_t next_ = 0;
};

}  // namespace mbot
