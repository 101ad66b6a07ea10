#include "scan_stream_parser.hpp"

#include <stdexcept>
#include <string>

namespace slamnav::rplidar {

ScanStreamParser::ScanStreamParser(uint8_t answer_type)
    : type_(answer_type), frame_size_(scan_frame_size(answer_type)), capsules_(answer_type) {
  if (frame_size_ == 0) {
    throw std::invalid_argument("answer type " + std::to_string(answer_type) +
                                " is not a scan answer");
  }
}

bool ScanStreamParser::frame_is_valid(const uint8_t* frame) const {
  if (type_ == ans::kMeasurement) {
    Measurement m;
    return decode_standard_node(frame, m);
  }
  return capsule_is_valid(frame, frame_size_);
}

void ScanStreamParser::skip_byte() {
  if (in_sync_) ++stats_.bad_frames;
  in_sync_ = false;
  ++stats_.skipped_bytes;
  ++pos_;
  // The capsule after a gap spans an unknown angle: start the interpolation afresh.
  capsules_.reset();
}

void ScanStreamParser::feed(const uint8_t* data, size_t size, std::vector<Measurement>& out) {
  buffer_.insert(buffer_.end(), data, data + size);
  while (buffer_.size() - pos_ >= frame_size_) {
    const uint8_t* frame = buffer_.data() + pos_;
    if (!frame_is_valid(frame)) {
      skip_byte();
      continue;
    }
    in_sync_ = true;
    ++stats_.frames;
    if (type_ == ans::kMeasurement) {
      Measurement m;
      decode_standard_node(frame, m);
      out.push_back(m);
    } else {
      capsules_.push(frame, out);
    }
    pos_ += frame_size_;
  }
  // Keep only the unparsed tail; amortised O(1) per byte.
  if (pos_ > 4096 || pos_ == buffer_.size()) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos_));
    pos_ = 0;
  }
}

}  // namespace slamnav::rplidar
