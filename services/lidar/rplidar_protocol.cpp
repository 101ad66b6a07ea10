#include "rplidar_protocol.hpp"

#include <algorithm>
#include <cmath>

namespace slamnav::rplidar {
namespace {

constexpr int kFullTurnQ16 = 360 << 16;
// 96 samples at the slowest rate we accept (2 kHz) and the fastest spin (20 Hz): 346 degrees
// would be absurd; real capsules span 2-25 degrees.
constexpr int kMaxCapsuleSpanDeg = 60;

uint16_t read_u16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
uint32_t read_u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
void write_u16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v & 0xFF);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void write_u32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>((v >> (8 * i)) & 0xFF);
}

void write_capsule_start(uint8_t* out, uint16_t start_angle_q6, bool new_scan) {
  write_u16(out + 2, static_cast<uint16_t>((start_angle_q6 & 0x7FFF) | (new_scan ? 0x8000 : 0)));
}

// One decoded capsule sample. `encoder_q16` is the turret angle the sample was taken at
// (it decides the revolution boundary); `angle_q16` includes the optics compensation.
void emit(int angle_q16, int encoder_q16, int step_q16, uint32_t dist_q2, uint8_t quality,
          std::vector<Measurement>& out) {
  int wrapped = angle_q16 % kFullTurnQ16;
  if (wrapped < 0) wrapped += kFullTurnQ16;
  Measurement m;
  m.angle_deg = static_cast<float>(wrapped) / 65536.0f;
  m.distance_mm = static_cast<float>(dist_q2) / 4.0f;
  m.quality = dist_q2 != 0 ? quality : 0;
  m.start = (encoder_q16 % kFullTurnQ16) < step_q16;  // the first sample at or past 0°
  out.push_back(m);
}

// Ultra cabins' 10-bit predictions; these two codes mean "no return".
constexpr int kPredictInvalidHigh = 0x1FF;
constexpr int kPredictInvalidLow = -512;

int ultra_predict(uint32_t distance_mm, uint32_t base_mm, uint32_t level) {
  if (distance_mm == 0) return kPredictInvalidHigh;
  const double scaled = std::round((static_cast<double>(distance_mm) - base_mm) / (1u << level));
  if (scaled <= kPredictInvalidLow || scaled >= kPredictInvalidHigh) return kPredictInvalidHigh;
  return static_cast<int>(scaled);
}

}  // namespace

std::vector<uint8_t> encode_request(uint8_t command, const std::vector<uint8_t>& payload) {
  std::vector<uint8_t> out{kRequestSync, command};
  if (command & 0x80) {
    out.push_back(static_cast<uint8_t>(payload.size()));
    out.insert(out.end(), payload.begin(), payload.end());
    uint8_t checksum = 0;
    for (uint8_t b : out) checksum ^= b;
    out.push_back(checksum);
  }
  return out;
}

void encode_descriptor(const Descriptor& d, uint8_t* out) {
  out[0] = kAnswerSync1;
  out[1] = kAnswerSync2;
  write_u32(out + 2, (d.size & 0x3FFFFFFF) | (static_cast<uint32_t>(d.send_mode & 0x3) << 30));
  out[6] = d.type;
}

bool decode_descriptor(const uint8_t* in, Descriptor& out) {
  if (in[0] != kAnswerSync1 || in[1] != kAnswerSync2) return false;
  const uint32_t word = read_u32(in + 2);
  out.size = word & 0x3FFFFFFF;
  out.send_mode = static_cast<uint8_t>(word >> 30);
  out.type = in[6];
  return true;
}

size_t scan_frame_size(uint8_t answer_type) {
  switch (answer_type) {
    case ans::kMeasurement:
      return 5;
    case ans::kCapsuled:
      return 84;
    case ans::kDenseCapsuled:
      return 84;
    case ans::kUltraCapsuled:
      return 132;
    default:
      return 0;
  }
}

size_t samples_per_frame(uint8_t answer_type) {
  switch (answer_type) {
    case ans::kMeasurement:
      return 1;
    case ans::kCapsuled:
      return 32;
    case ans::kDenseCapsuled:
      return 40;
    case ans::kUltraCapsuled:
      return 96;
    default:
      return 0;
  }
}

bool decode_standard_node(const uint8_t* in, Measurement& out) {
  const bool start = in[0] & 0x1;
  const bool not_start = in[0] & 0x2;
  if (start == not_start) return false;
  if (!(in[1] & 0x1)) return false;  // check bit
  const int angle_q6 = (in[1] >> 1) | (in[2] << 7);
  if (angle_q6 >= 360 * 64) return false;
  out.start = start;
  out.quality = static_cast<uint8_t>(in[0] & 0xFC);
  out.angle_deg = static_cast<float>(angle_q6) / 64.0f;
  out.distance_mm = static_cast<float>(read_u16(in + 3)) / 4.0f;
  return true;
}

void encode_standard_node(const Measurement& m, uint8_t* out) {
  const int angle_q6 =
      std::clamp(static_cast<int>(std::lround(m.angle_deg * 64.0f)), 0, 360 * 64 - 1);
  const auto dist_q2 =
      static_cast<uint16_t>(std::clamp(std::lround(m.distance_mm * 4.0f), 0L, 65535L));
  out[0] = static_cast<uint8_t>((m.quality & 0xFC) | (m.start ? 0x1 : 0x2));
  out[1] = static_cast<uint8_t>(((angle_q6 & 0x7F) << 1) | 0x1);
  out[2] = static_cast<uint8_t>(angle_q6 >> 7);
  write_u16(out + 3, dist_q2);
}

bool capsule_is_valid(const uint8_t* in, size_t size) {
  if ((in[0] >> 4) != 0xA || (in[1] >> 4) != 0x5) return false;
  if (capsule_start_angle_q6(in) >= 360 * 64) return false;
  uint8_t checksum = 0;
  for (size_t i = 2; i < size; ++i) checksum ^= in[i];
  return checksum == static_cast<uint8_t>((in[0] & 0xF) | ((in[1] & 0xF) << 4));
}

void seal_capsule(uint8_t* capsule, size_t size) {
  uint8_t checksum = 0;
  for (size_t i = 2; i < size; ++i) checksum ^= capsule[i];
  capsule[0] = static_cast<uint8_t>(0xA0 | (checksum & 0xF));
  capsule[1] = static_cast<uint8_t>(0x50 | (checksum >> 4));
}

uint16_t capsule_start_angle_q6(const uint8_t* capsule) {
  return static_cast<uint16_t>(read_u16(capsule + 2) & 0x7FFF);
}

bool capsule_new_scan(const uint8_t* capsule) {
  return read_u16(capsule + 2) & 0x8000;
}

void encode_express_capsule(uint16_t start_angle_q6, bool new_scan,
                            const ExpressSample (&samples)[32], uint8_t* out) {
  write_capsule_start(out, start_angle_q6, new_scan);
  for (int cabin = 0; cabin < 16; ++cabin) {
    const ExpressSample& a = samples[2 * cabin];
    const ExpressSample& b = samples[2 * cabin + 1];
    uint8_t* c = out + 4 + 5 * cabin;
    write_u16(c,
              static_cast<uint16_t>(((a.distance_mm & 0x3FFF) << 2) | ((a.offset_q3 >> 4) & 0x3)));
    write_u16(c + 2,
              static_cast<uint16_t>(((b.distance_mm & 0x3FFF) << 2) | ((b.offset_q3 >> 4) & 0x3)));
    c[4] = static_cast<uint8_t>((a.offset_q3 & 0xF) | ((b.offset_q3 & 0xF) << 4));
  }
  seal_capsule(out, 84);
}

void encode_dense_capsule(uint16_t start_angle_q6, bool new_scan,
                          const uint16_t (&distances_mm)[40], uint8_t* out) {
  write_capsule_start(out, start_angle_q6, new_scan);
  for (int i = 0; i < 40; ++i) write_u16(out + 4 + 2 * i, distances_mm[i]);
  seal_capsule(out, 84);
}

uint32_t varbitscale_decode(uint32_t scaled, uint32_t& scale_level) {
  // (scaled base, level, distance base): each band doubles the step of the one below.
  static constexpr uint32_t kBands[][3] = {
      {3328, 4, 1u << 14}, {1792, 3, 1u << 12}, {1280, 2, 1u << 11}, {512, 1, 1u << 9}, {0, 0, 0}};
  for (const auto& band : kBands) {
    if (scaled >= band[0]) {
      scale_level = band[1];
      return band[2] + ((scaled - band[0]) << band[1]);
    }
  }
  scale_level = 0;
  return 0;
}

uint32_t varbitscale_encode(uint32_t distance_mm) {
  static constexpr uint32_t kBands[][3] = {
      {1u << 14, 4, 3328}, {1u << 12, 3, 1792}, {1u << 11, 2, 1280}, {1u << 9, 1, 512}, {0, 0, 0}};
  for (const auto& band : kBands) {
    if (distance_mm >= band[0]) {
      return std::min<uint32_t>(0xFFF, band[2] + ((distance_mm - band[0]) >> band[1]));
    }
  }
  return 0;
}

void encode_ultra_capsule(uint16_t start_angle_q6, bool new_scan,
                          const uint32_t (&distances_mm)[96], uint32_t next_capsule_first_mm,
                          uint8_t* out) {
  write_capsule_start(out, start_angle_q6, new_scan);
  for (int cabin = 0; cabin < 32; ++cabin) {
    const uint32_t major = varbitscale_encode(distances_mm[3 * cabin]);
    const uint32_t next_mm = cabin < 31 ? distances_mm[3 * (cabin + 1)] : next_capsule_first_mm;
    // Predict from what the decoder will see: the quantised majors.
    uint32_t level1 = 0;
    uint32_t level2 = 0;
    uint32_t base1 = varbitscale_decode(major, level1);
    const uint32_t base2 = varbitscale_decode(varbitscale_encode(next_mm), level2);
    if (base1 == 0 && base2 != 0) {
      base1 = base2;
      level1 = level2;
    }
    const int p1 = ultra_predict(distances_mm[3 * cabin + 1], base1, level1);
    const int p2 = ultra_predict(distances_mm[3 * cabin + 2], base2, level2);
    const uint32_t word = (major & 0xFFF) | ((static_cast<uint32_t>(p1) & 0x3FF) << 12) |
                          ((static_cast<uint32_t>(p2) & 0x3FF) << 22);
    write_u32(out + 4 + 4 * cabin, word);
  }
  seal_capsule(out, 132);
}

CapsuleDecoder::CapsuleDecoder(uint8_t answer_type)
    : type_(answer_type), size_(scan_frame_size(answer_type)), previous_(size_) {}

void CapsuleDecoder::push(const uint8_t* capsule, std::vector<Measurement>& out) {
  // The device sets the flag on the first capsule of a new measurement stream.
  if (capsule_new_scan(capsule)) have_previous_ = false;
  if (have_previous_) {
    const int start_q8 = capsule_start_angle_q6(previous_.data()) << 2;
    const int end_q8 = capsule_start_angle_q6(capsule) << 2;
    int span_q8 = end_q8 - start_q8;
    if (span_q8 < 0) span_q8 += 360 << 8;
    // One capsule covers a few degrees; a wide span means the two are not neighbours
    // (a capsule was lost, or noise passed the checksum): its samples would be misplaced.
    if (span_q8 > (kMaxCapsuleSpanDeg << 8)) {
      std::copy(capsule, capsule + size_, previous_.begin());
      return;
    }
    const int step_q16 = (span_q8 << 8) / static_cast<int>(samples_per_frame(type_));
    switch (type_) {
      case ans::kCapsuled:
        decode_express(start_q8, step_q16, out);
        break;
      case ans::kDenseCapsuled:
        decode_dense(start_q8, step_q16, out);
        break;
      case ans::kUltraCapsuled:
        decode_ultra(capsule, start_q8, step_q16, out);
        break;
      default:
        break;
    }
  }
  std::copy(capsule, capsule + size_, previous_.begin());
  have_previous_ = true;
}

void CapsuleDecoder::decode_express(int start_q8, int step_q16, std::vector<Measurement>& out) {
  int encoder_q16 = start_q8 << 8;
  for (int cabin = 0; cabin < 16; ++cabin) {
    const uint8_t* c = previous_.data() + 4 + 5 * cabin;
    const uint16_t words[2] = {read_u16(c), read_u16(c + 2)};
    const int offsets_q3[2] = {(c[4] & 0xF) | ((words[0] & 0x3) << 4),
                               (c[4] >> 4) | ((words[1] & 0x3) << 4)};
    for (int k = 0; k < 2; ++k) {
      emit(encoder_q16 - (offsets_q3[k] << 13), encoder_q16, step_q16, words[k] & 0xFFFC, 188, out);
      encoder_q16 += step_q16;
    }
  }
}

void CapsuleDecoder::decode_dense(int start_q8, int step_q16, std::vector<Measurement>& out) {
  int encoder_q16 = start_q8 << 8;
  for (int i = 0; i < 40; ++i) {
    const uint32_t dist_mm = read_u16(previous_.data() + 4 + 2 * i);
    emit(encoder_q16, encoder_q16, step_q16, dist_mm << 2, 188, out);
    encoder_q16 += step_q16;
  }
}

void CapsuleDecoder::decode_ultra(const uint8_t* next, int start_q8, int step_q16,
                                  std::vector<Measurement>& out) {
  int encoder_q16 = start_q8 << 8;
  for (int cabin = 0; cabin < 32; ++cabin) {
    const uint32_t word = read_u32(previous_.data() + 4 + 4 * cabin);
    const uint32_t next_word =
        cabin < 31 ? read_u32(previous_.data() + 4 + 4 * (cabin + 1)) : read_u32(next + 4);
    const int predict1 = static_cast<int32_t>(word << 10) >> 22;  // bits 12..21, signed
    const int predict2 = static_cast<int32_t>(word) >> 22;        // bits 22..31, signed
    uint32_t level1 = 0;
    uint32_t level2 = 0;
    const uint32_t major = varbitscale_decode(word & 0xFFF, level1);
    const uint32_t major2 = varbitscale_decode(next_word & 0xFFF, level2);
    uint32_t base1 = major;
    if (major == 0 && major2 != 0) {
      base1 = major2;
      level1 = level2;
    }
    auto predicted = [](int predict, uint32_t base, uint32_t level) -> uint32_t {
      if (predict == kPredictInvalidHigh || predict == kPredictInvalidLow) return 0;
      const long mm = static_cast<long>(base) + static_cast<long>(predict) * (1L << level);
      return mm > 0 ? static_cast<uint32_t>(mm) << 2 : 0;
    };
    const uint32_t dist_q2[3] = {major << 2, predicted(predict1, base1, level1),
                                 predicted(predict2, major2, level2)};
    for (uint32_t d : dist_q2) {
      emit(encoder_q16, encoder_q16, step_q16, d, 188, out);
      encoder_q16 += step_q16;
    }
  }
}

}  // namespace slamnav::rplidar
