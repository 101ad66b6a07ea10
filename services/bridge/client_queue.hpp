#pragma once
// What one client has yet to receive: a queue bounded in bytes that drops its oldest frames
// when full (a live view wants the newest data, and a slow client must not grow the bridge),
// and a byte budget per second (a token bucket) that paces what leaves it.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace slamnav::bridge {

struct QueuedFrame {
  uint32_t channel_id = 0;
  std::string bytes;
};

class ClientQueue {
 public:
  // `max_bytes`: what may wait; `bytes_per_second` and `burst_bytes`: the token bucket.
  ClientQueue(size_t max_bytes, double bytes_per_second, double burst_bytes);

  // With `replace`, a frame of the same channel still waiting is dropped first (a map
  // superseded by a newer one). Then the oldest frames go until the new one fits; a frame
  // larger than max_bytes on its own is dropped. Every frame dropped is counted.
  void push(QueuedFrame frame, bool replace);
  // The next frame if the budget allows at `now_s` (seconds on any steady clock). A frame is
  // let out whenever the budget is positive, so one larger than the burst still leaves; the
  // budget then goes negative and the next ones wait for it to refill.
  std::optional<QueuedFrame> pop(double now_s);

  bool empty() const { return frames_.empty(); }
  size_t queued_bytes() const { return queued_bytes_; }
  size_t size() const { return frames_.size(); }
  uint64_t dropped() const { return dropped_; }

 private:
  void drop_front();

  size_t max_bytes_;
  double bytes_per_second_;
  double burst_bytes_;
  double tokens_;
  std::optional<double> last_refill_s_;
  std::deque<QueuedFrame> frames_;
  size_t queued_bytes_ = 0;
  uint64_t dropped_ = 0;
};

}  // namespace slamnav::bridge
