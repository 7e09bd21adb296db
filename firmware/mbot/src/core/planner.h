// The motion planner (grbl's planner.c), in the main loop: it turns motion commands into the
// segments that the tick (stepper) runs, and never waits for the tick.
//
//   - A step move (G1..G4) becomes a profiled move of all six joints: accelerate, cruise, brake
//     (at most kMoveAccel and kMoveSpeed for the joint that moves farthest, the others scaled so
//     that all arrive together), so that the drives follow without saturating and no joint
//     overshoots its target -- nor so its limit.
//   - A streamed segment (G7) is queued behind the others.  Each segment must be one that the
//     joints can stop at the end of, within 0.1 deg of the limits (a segment that announces a
//     successor may be the last, when the host falls behind): a segment fast enough into a
//     limit to carry a joint beyond it is refused with error:9.  A full queue answers error:16
//     at once; the host retries (the reply to a queued segment is its flow control).
#pragma once
#include <stdint.h>

#include "errors.h"
#include "state.h"

namespace mbot {
namespace planner {

// Profiled moves: 3.5 rad/s and 11 rad/s^2 (Table 5.1's top speed is 7.6 rad/s; the drive
// brakes at > 100 rad/s^2 at 5 V), in sub-counts per outer period (and per period squared).
// At 15 rad/s^2 a joint reached the end of the ramp faster than the position loop asks for and,
// blind inside the last count, passed its target by up to 1.31 counts; at 11, 0.70 (Chapter 8).
constexpr float kMoveSpeed = 3.5f * 3.2e-3f * 667544.2f;
constexpr float kMoveAccel = 11.0f * 3.2e-3f * 3.2e-3f * 667544.2f;
static_assert(kMoveAccel * 256.0f <= 32767.0f,
              "Segment::accel holds the acceleration in Q8 as int16: at most 18.7 rad/s^2");

// G1..G4: the joints first .. first + count - 1 to targets [mdeg].
Error move(State& s, const int32_t* targets_mdeg, uint8_t first, uint8_t count, Rejection& why);
// G7: all six joints to end [mdeg] over duration [ms, in thousandths].
Error queue_segment(State& s, const int32_t* end_mdeg, int32_t duration_millis, bool more,
                    Rejection& why);
// G6 changed a joint's zero: the queued segments were in the old frame (critical section).
void cancel(State& s);

// The farthest a joint's plant angle may travel past the end of a segment at `speed_mdeg_s`
// toward it, when the reference stops there [mdeg] (measured on the harness's drive model:
// 0.06 deg at 0.25 rad/s, 0.5 deg at 1.57 rad/s; this bounds them with a margin).
int32_t stopping_overshoot_mdeg(uint32_t speed_mdeg_s);

}  // namespace planner
}  // namespace mbot
