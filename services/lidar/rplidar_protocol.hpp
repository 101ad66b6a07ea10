#pragma once
// The RPLIDAR serial protocol (Slamtec's protocol documents and SDK headers sl_lidar_cmd.h /
// sl_lidar_protocol.h are the reference). Pure functions: no I/O, used by the driver and by
// the emulator, so both sides of the wire share one definition.
//
// Angles on the wire are clockwise degrees seen from above, 0 = the sensor's front.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamnav::rplidar {

inline constexpr uint8_t kRequestSync = 0xA5;
inline constexpr uint8_t kAnswerSync1 = 0xA5;
inline constexpr uint8_t kAnswerSync2 = 0x5A;
inline constexpr size_t kDescriptorSize = 7;

namespace cmd {
inline constexpr uint8_t kStop = 0x25;
inline constexpr uint8_t kReset = 0x40;
inline constexpr uint8_t kScan = 0x20;
inline constexpr uint8_t kForceScan = 0x21;
inline constexpr uint8_t kExpressScan = 0x82;
inline constexpr uint8_t kGetInfo = 0x50;
inline constexpr uint8_t kGetHealth = 0x52;
inline constexpr uint8_t kGetSampleRate = 0x59;
inline constexpr uint8_t kGetLidarConf = 0x84;
inline constexpr uint8_t kMotorPwm = 0xF0;
inline constexpr uint8_t kGetAccBoardFlag = 0xFF;
}  // namespace cmd

namespace ans {
inline constexpr uint8_t kDeviceInfo = 0x04;
inline constexpr uint8_t kHealth = 0x06;
inline constexpr uint8_t kSampleRate = 0x15;
inline constexpr uint8_t kLidarConf = 0x20;
inline constexpr uint8_t kMeasurement = 0x81;    // SCAN: 5-byte nodes
inline constexpr uint8_t kCapsuled = 0x82;       // express: 84-byte capsules, 32 samples
inline constexpr uint8_t kUltraCapsuled = 0x84;  // ultra: 132-byte capsules, 96 samples
inline constexpr uint8_t kDenseCapsuled = 0x85;  // dense: 84-byte capsules, 40 samples
inline constexpr uint8_t kAccBoardFlag = 0xFF;
}  // namespace ans

namespace conf {
inline constexpr uint32_t kScanModeCount = 0x70;  // -> u16
inline constexpr uint32_t kUsPerSample = 0x71;    // (u16 mode) -> u32, Q8 microseconds
inline constexpr uint32_t kMaxDistance = 0x74;    // (u16 mode) -> u32, Q8 metres
inline constexpr uint32_t kAnswerType = 0x75;     // (u16 mode) -> u8
inline constexpr uint32_t kTypicalMode = 0x7C;    // -> u16
inline constexpr uint32_t kModeName = 0x7F;       // (u16 mode) -> NUL-terminated string
}  // namespace conf

// Request: A5 cmd, and for commands with bit 7 set: size payload checksum (XOR of all before).
std::vector<uint8_t> encode_request(uint8_t command, const std::vector<uint8_t>& payload = {});

struct Descriptor {
  uint32_t size = 0;      // bytes of one answer (30 bits)
  uint8_t send_mode = 0;  // 0 = single answer, 1 = a stream of answers
  uint8_t type = 0;       // ans::*
};
void encode_descriptor(const Descriptor& d, uint8_t* out);
// False when the bytes do not start with A5 5A.
bool decode_descriptor(const uint8_t* in, Descriptor& out);

// Bytes per answer frame of a scan answer type; 0 for non-scan types.
size_t scan_frame_size(uint8_t answer_type);
// Samples carried by one frame of that type.
size_t samples_per_frame(uint8_t answer_type);

struct Measurement {
  float angle_deg = 0.0f;    // clockwise, [0, 360)
  float distance_mm = 0.0f;  // 0 = no return
  uint8_t quality = 0;
  bool start = false;  // first sample of a new revolution
};

// SCAN nodes: quality/start bits, angle_q6 with check bit, distance_q2.
// False when the start bits or the check bit are inconsistent, or the angle is >= 360.
bool decode_standard_node(const uint8_t* in, Measurement& out);
void encode_standard_node(const Measurement& m, uint8_t* out);

// Capsules: byte 0 = 0xA | checksum low nibble, byte 1 = 0x5 | checksum high nibble,
// checksum = XOR of bytes 2.. ; bytes 2-3 = start angle q6 | new-scan flag (bit 15).
bool capsule_is_valid(const uint8_t* in, size_t size);
void seal_capsule(uint8_t* capsule, size_t size);
uint16_t capsule_start_angle_q6(const uint8_t* capsule);
bool capsule_new_scan(const uint8_t* capsule);

// Express cabin sample: distance and the angle compensation dθ (Q3 degrees, 0..63).
struct ExpressSample {
  uint16_t distance_mm = 0;  // < 16384
  uint8_t offset_q3 = 0;
};
void encode_express_capsule(uint16_t start_angle_q6, bool new_scan,
                            const ExpressSample (&samples)[32], uint8_t* out);
void encode_dense_capsule(uint16_t start_angle_q6, bool new_scan,
                          const uint16_t (&distances_mm)[40], uint8_t* out);
// Ultra capsules predict samples 2 and 3 of each cabin from the cabin's and the next cabin's
// major distance, so the encoder needs the first distance of the following capsule.
// Samples the 10-bit prediction cannot hold are sent as "no return", as the device does.
void encode_ultra_capsule(uint16_t start_angle_q6, bool new_scan,
                          const uint32_t (&distances_mm)[96], uint32_t next_capsule_first_mm,
                          uint8_t* out);

// Ultra capsules' 12-bit variable-scale distance code.
uint32_t varbitscale_decode(uint32_t scaled, uint32_t& scale_level);
uint32_t varbitscale_encode(uint32_t distance_mm);

// Turns consecutive capsules into measurements. A capsule's samples are spread between its
// start angle and the next capsule's, so each push decodes the previous capsule.
class CapsuleDecoder {
 public:
  explicit CapsuleDecoder(uint8_t answer_type);
  // `capsule` must be valid (capsule_is_valid). Appends the previous capsule's samples.
  void push(const uint8_t* capsule, std::vector<Measurement>& out);
  // Forget the previous capsule (after a lost or corrupt frame the angle span is unknown).
  void reset() { have_previous_ = false; }

 private:
  void decode_express(int start_q8, int angle_step_q16, std::vector<Measurement>& out);
  void decode_dense(int start_q8, int angle_step_q16, std::vector<Measurement>& out);
  void decode_ultra(const uint8_t* next, int start_q8, int angle_step_q16,
                    std::vector<Measurement>& out);

  uint8_t type_;
  size_t size_;
  bool have_previous_ = false;
  std::vector<uint8_t> previous_;
};

}  // namespace slamnav::rplidar
