#include "bridge/client_queue.hpp"

#include <algorithm>

namespace slamnav::bridge {

ClientQueue::ClientQueue(size_t max_bytes, double bytes_per_second, double burst_bytes)
    : max_bytes_(max_bytes),
      bytes_per_second_(bytes_per_second),
      burst_bytes_(burst_bytes),
      tokens_(burst_bytes) {}

void ClientQueue::push(QueuedFrame frame, bool replace) {
  for (auto it = frames_.begin(); replace && it != frames_.end();) {
    if (it->channel_id != frame.channel_id) {
      ++it;
      continue;
    }
    queued_bytes_ -= it->bytes.size();
    ++dropped_;
    it = frames_.erase(it);
  }
  if (frame.bytes.size() > max_bytes_) {
    ++dropped_;
    return;
  }
  while (queued_bytes_ + frame.bytes.size() > max_bytes_) drop_front();
  queued_bytes_ += frame.bytes.size();
  frames_.push_back(std::move(frame));
}

std::optional<QueuedFrame> ClientQueue::pop(double now_s) {
  if (last_refill_s_)
    tokens_ = std::min(burst_bytes_, tokens_ + (now_s - *last_refill_s_) * bytes_per_second_);
  last_refill_s_ = now_s;
  if (frames_.empty() || tokens_ <= 0.0) return std::nullopt;
  QueuedFrame frame = std::move(frames_.front());
  frames_.pop_front();
  queued_bytes_ -= frame.bytes.size();
  tokens_ -= static_cast<double>(frame.bytes.size());
  return frame;
}

void ClientQueue::drop_front() {
  queued_bytes_ -= frames_.front().bytes.size();
  frames_.pop_front();
  ++dropped_;
}

}  // namespace slamnav::bridge
