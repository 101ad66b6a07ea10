#pragma once
// Items handed from one thread to a select loop: push() from any thread, and fd() becomes
// readable until take_all() empties the queue (an eventfd), so LcmNode::watch_fd can wait on
// it beside LCM.
#include <sys/eventfd.h>
#include <unistd.h>

#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace slamnav::bridge {

template <class T>
class WakeupQueue {
 public:
  WakeupQueue() : fd_(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
    if (fd_ < 0) throw std::runtime_error("eventfd failed");
  }
  ~WakeupQueue() { ::close(fd_); }
  WakeupQueue(const WakeupQueue&) = delete;
  WakeupQueue& operator=(const WakeupQueue&) = delete;

  void push(T item) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      items_.push_back(std::move(item));
    }
    const uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(fd_, &one, sizeof(one));
  }

  std::vector<T> take_all() {
    uint64_t count = 0;
    [[maybe_unused]] const ssize_t n = ::read(fd_, &count, sizeof(count));
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<T> items;
    items.swap(items_);
    return items;
  }

  int fd() const { return fd_; }

 private:
  int fd_;
  std::mutex mutex_;
  std::vector<T> items_;
};

}  // namespace slamnav::bridge
