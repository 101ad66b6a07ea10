#include "slamnav/common/lcm_log.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace slamnav {

namespace {

// lcm-logger's event header: magic, event number, time stamp, channel length, data length, all
// big-endian (LCM's eventlog.c), then the channel's name and the message's bytes.
constexpr uint32_t kEventMagic = 0xEDA1DA01;
constexpr int64_t kHeaderBytes = 4 + 8 + 8 + 4 + 4;

uint64_t big_endian(const unsigned char* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

LcmLogReader::LcmLogReader(const std::string& path)
    : path_(path), file_(std::fopen(path.c_str(), "rb"), &std::fclose) {
  struct stat st {};
  if (!file_ || fstat(fileno(file_.get()), &st) != 0 || S_ISDIR(st.st_mode))
    throw std::runtime_error(path + ": cannot open as an LCM log" +
                             (errno != 0 ? std::string(": ") + std::strerror(errno) : ""));
  size_ = static_cast<int64_t>(st.st_size);
}

const lcm::LogEvent* LcmLogReader::next() {
  FILE* f = file_.get();
  // The size now: a log being recorded grows, and what is beyond this size is read next time.
  struct stat st {};
  if (fstat(fileno(f), &st) == 0) size_ = std::max(size_, static_cast<int64_t>(st.st_size));
  for (;;) {
    const int64_t at = ftello(f);
    if (at >= size_) return nullptr;
    unsigned char header[kHeaderBytes];
    const auto got = static_cast<int64_t>(std::fread(header, 1, sizeof(header), f));
    if (got == 0) return nullptr;
    const bool whole_header = got == kHeaderBytes && big_endian(header, 4) == kEventMagic;
    const auto channel_bytes = static_cast<int64_t>(big_endian(header + 20, 4));
    const auto data_bytes = static_cast<int64_t>(big_endian(header + 24, 4));
    if (!whole_header || channel_bytes + data_bytes > size_ - at - kHeaderBytes ||
        data_bytes > INT32_MAX) {
      skip_to_next_header(at);
      continue;
    }
    event_.eventnum = static_cast<int64_t>(big_endian(header + 4, 8));
    event_.timestamp = static_cast<int64_t>(big_endian(header + 12, 8));
    event_.channel.resize(static_cast<size_t>(channel_bytes));
    data_.resize(static_cast<size_t>(data_bytes));
    if (std::fread(event_.channel.data(), 1, event_.channel.size(), f) != event_.channel.size() ||
        std::fread(data_.data(), 1, data_.size(), f) != data_.size()) {
      skip_to_next_header(at);  // the file shrank under us
      continue;
    }
    event_.datalen = static_cast<int32_t>(data_bytes);
    event_.data = data_.data();
    return &event_;
  }
}

void LcmLogReader::skip_to_next_header(int64_t from) {
  FILE* f = file_.get();
  fseeko(f, from + 1, SEEK_SET);
  uint32_t window = 0;
  int64_t read = 0;
  for (int c; window != kEventMagic && (c = std::fgetc(f)) != EOF; ++read)
    window = (window << 8) | static_cast<uint32_t>(c);
  const int64_t next = window == kEventMagic ? std::min(from + 1 + read - 4, size_) : size_;
  count_skipped(from, next - from);
  fseeko(f, next, SEEK_SET);
}

void LcmLogReader::count_skipped(int64_t at, int64_t bytes) {
  if (first_skipped_at_ < 0) first_skipped_at_ = at;
  skipped_bytes_ += bytes;
}

std::string LcmLogReader::damage_note() const {
  if (!damaged()) return "";
  return path_ + ": " + std::to_string(skipped_bytes_) +
         " bytes that are not whole events were skipped, the first at byte " +
         std::to_string(first_skipped_at_) + " (a truncated or damaged log)";
}

}  // namespace slamnav
