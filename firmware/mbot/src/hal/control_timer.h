// The control tick: Timer1 (no prescaler, CTC) interrupts every 800 us (Eq. (52)); the outer
// loop runs on every fourth tick inside the core (3.2 ms, Eq. (100)).
//
// The sampling instant is fixed to the timer, to the cycle: the interrupt waits until
// kSyncCycles after the compare match before it reads the sensors, so that the latency of its
// entry (another interrupt or a critical section in progress) does not move the sampling
// instant, nor anything after it.  The tick
// runs with interrupts disabled (it takes < 200 us; the USART's two-byte receive FIFO holds
// 350 us of input); a tick that enters after its sampling instant is reported as an overrun.
// Arduino's Timer0 interrupt (millis) is switched off: nothing here uses it.
#pragma once
#include "../core/state.h"

namespace control_timer {

// Cycles from the compare match to the sampling instant: the longest critical section of the
// main loop (Robot::move, 363 cycles; the receive interrupt takes about 100) plus this
// interrupt's own entry and prologue (about 70) must fit, with a margin.
constexpr uint16_t kSyncCycles = 512;

// The controller's one state, whose tick this interrupt runs (a global: the interrupt reaches
// every field at a fixed address, without a pointer).
extern mbot::State state;

void begin();

}  // namespace control_timer
