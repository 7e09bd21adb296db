// A scope in which the control-tick interrupt cannot run (no-op on the host).
#pragma once
#ifdef __AVR__
#include <avr/io.h>
#include <avr/interrupt.h>
namespace mbot {
class CriticalSection {
 public:
  CriticalSection() : sreg_(SREG) { cli(); }
  ~CriticalSection() { SREG = sreg_; }
 private:
  uint8_t sreg_;
};
}  // namespace mbot
#else
namespace mbot {
// (The host has no interrupts.  A test may set interrupt_point to run one where an interrupt
// could, on entry to each critical section, to drive the tick's interleavings with the main
// loop deterministically.)
extern void (*interrupt_point)();
class CriticalSection {
 public:
  CriticalSection() {
    if (interrupt_point) interrupt_point();
  }
};
}  // namespace mbot
#endif
