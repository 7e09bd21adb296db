// The receive ring between the UART's receive interrupt and the main loop, with the events that
// happened between two bytes carried at that position in the stream: bytes lost there (the ring
// was full, or the USART overran or framed a byte badly), and the reset byte (Ctrl-X).  So the
// main loop knows exactly which line lost bytes, and the reset drops exactly the line that was
// partial when it arrived -- not the complete commands queued before it.
#pragma once
#include <stdint.h>

namespace mbot {

class ReceiveBuffer {
 public:
  static constexpr uint8_t kSize = 128;  // a power of two
  static constexpr int16_t kNothing = -1;
  // Bits above the byte in what pop() returns: what happened just before this byte.
  static constexpr int16_t kLostBefore = 0x100;   // bytes were lost here
  static constexpr int16_t kResetBefore = 0x200;  // the reset byte arrived here

  // Interrupt side.
  void push(uint8_t byte) {
    const uint8_t next = static_cast<uint8_t>((head_ + 1) & (kSize - 1));
    if (next == tail_) {  // full: the byte is lost, and the next one that fits says so
      pending_ |= kPendingLost;
      return;
    }
    const uint8_t index = static_cast<uint8_t>(head_ >> 3), bit = static_cast<uint8_t>(1u << (head_ & 7));
    lost_[index] = static_cast<uint8_t>((pending_ & kPendingLost) ? lost_[index] | bit : lost_[index] & ~bit);
    reset_[index] = static_cast<uint8_t>((pending_ & kPendingReset) ? reset_[index] | bit : reset_[index] & ~bit);
    pending_ = 0;
    bytes_[head_] = byte;
    head_ = next;
  }
  void lose() { pending_ |= kPendingLost; }  // a byte the USART lost or received damaged
  // The bytes lost before a reset belonged to the line it drops.
  void reset() { pending_ = kPendingReset; }

  // Main loop side: the next byte with its marks, or kNothing.  (Only the interrupt writes
  // the mark bits, the main loop only reads them: no read-modify-write is shared.)
  int16_t pop() {
    const uint8_t tail = tail_;
    if (tail == head_) return kNothing;
    const uint8_t index = static_cast<uint8_t>(tail >> 3), bit = static_cast<uint8_t>(1u << (tail & 7));
    int16_t value = bytes_[tail];
    if (lost_[index] & bit) value |= kLostBefore;
    if (reset_[index] & bit) value |= kResetBefore;
    tail_ = static_cast<uint8_t>((tail + 1) & (kSize - 1));
    return value;
  }

 private:
  static constexpr uint8_t kPendingLost = 1, kPendingReset = 2;
  volatile uint8_t bytes_[kSize] = {};
  volatile uint8_t lost_[kSize / 8] = {};
  volatile uint8_t reset_[kSize / 8] = {};
  volatile uint8_t head_ = 0, tail_ = 0;
  volatile uint8_t pending_ = 0;  // (interrupt only)
};

}  // namespace mbot
