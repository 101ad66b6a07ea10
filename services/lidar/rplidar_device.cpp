#include "rplidar_device.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "slamnav/common/process_stats.hpp"
#include "slamnav/common/time_units.hpp"

namespace slamnav::lidar {
namespace {

using rplidar::Descriptor;
namespace cmd = rplidar::cmd;
namespace ans = rplidar::ans;
namespace conf = rplidar::conf;

// After STOP the device may still send for a moment; this long of silence means it stopped.
constexpr int kStopDrainMs = 20;
constexpr int kHealthAttempts = 3;
// Health and info answers are 3 and 20 bytes; refuse absurd sizes from a device gone wrong.
constexpr uint32_t kMaxAnswerSize = 1024;

uint32_t le32(const std::vector<uint8_t>& v, size_t at) {
  return static_cast<uint32_t>(v[at]) | (static_cast<uint32_t>(v[at + 1]) << 8) |
         (static_cast<uint32_t>(v[at + 2]) << 16) | (static_cast<uint32_t>(v[at + 3]) << 24);
}

std::vector<uint8_t> le_bytes(uint32_t value, int count) {
  std::vector<uint8_t> out;
  for (int i = 0; i < count; ++i) out.push_back(static_cast<uint8_t>((value >> (8 * i)) & 0xFF));
  return out;
}

}  // namespace

std::string describe(const DeviceInfo& info) {
  return fmt::format("model 0x{:02X}, firmware {}.{:02d}, hardware {}, serial {}", info.model,
                     info.firmware_major, info.firmware_minor, info.hardware, info.serial);
}

RplidarDevice::RplidarDevice(LidarConfig config) : config_(std::move(config)) {}

std::vector<uint8_t> RplidarDevice::read_exact(size_t size, const char* what) {
  const int64_t deadline = monotonic_us() + to_microseconds(config_.reply_timeout);
  uint8_t buf[512];
  while (pending_.size() < size) {
    const int64_t left_ms = (deadline - monotonic_us()) / 1000;
    if (left_ms <= 0) {
      throw DeviceError(
          fmt::format("{}: answer cut short ({} of {} bytes)", what, pending_.size(), size));
    }
    const size_t n = port_.read_some(buf, sizeof(buf), static_cast<int>(left_ms));
    pending_.insert(pending_.end(), buf, buf + n);
  }
  std::vector<uint8_t> out(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(size));
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(size));
  return out;
}

Descriptor RplidarDevice::read_descriptor(const char* what) {
  const int64_t deadline = monotonic_us() + to_microseconds(config_.reply_timeout);
  uint8_t buf[512];
  for (;;) {
    // Skip anything before A5 5A: leftovers of a scan, or a late answer to an earlier request.
    auto it = pending_.begin();
    while (it + 1 < pending_.end() &&
           !(it[0] == rplidar::kAnswerSync1 && it[1] == rplidar::kAnswerSync2))
      ++it;
    pending_.erase(pending_.begin(), it);
    if (pending_.size() >= rplidar::kDescriptorSize) {
      Descriptor d;
      rplidar::decode_descriptor(pending_.data(), d);
      pending_.erase(pending_.begin(), pending_.begin() + rplidar::kDescriptorSize);
      return d;
    }
    const int64_t left_ms = (deadline - monotonic_us()) / 1000;
    if (left_ms <= 0) {
      throw DeviceError(
          fmt::format("{}: no answer within {:.0f} ms", what, config_.reply_timeout * 1e3));
    }
    const size_t n = port_.read_some(buf, sizeof(buf), static_cast<int>(left_ms));
    pending_.insert(pending_.end(), buf, buf + n);
  }
}

std::vector<uint8_t> RplidarDevice::request(uint8_t command, const std::vector<uint8_t>& payload,
                                            uint8_t expected_type, const char* what) {
  const auto bytes = rplidar::encode_request(command, payload);
  port_.write_all(bytes.data(), bytes.size());
  const Descriptor d = read_descriptor(what);
  if (d.type != expected_type) {
    throw DeviceError(fmt::format("{}: answer type 0x{:02X} where 0x{:02X} was expected", what,
                                  d.type, expected_type));
  }
  if (d.size > kMaxAnswerSize)
    throw DeviceError(fmt::format("{}: implausible answer size {}", what, d.size));
  return read_exact(d.size, what);
}

std::optional<std::vector<uint8_t>> RplidarDevice::lidar_conf(uint32_t type,
                                                              std::optional<uint16_t> mode) {
  std::vector<uint8_t> payload = le_bytes(type, 4);
  if (mode) {
    const auto m = le_bytes(*mode, 2);
    payload.insert(payload.end(), m.begin(), m.end());
  }
  try {
    auto answer = request(cmd::kGetLidarConf, payload, ans::kLidarConf, "GET_LIDAR_CONF");
    if (answer.size() < 4 || le32(answer, 0) != type) return std::nullopt;
    answer.erase(answer.begin(), answer.begin() + 4);
    return answer;
  } catch (const DeviceError& e) {
    spdlog::debug("GET_LIDAR_CONF 0x{:X}: {}", type, e.what());
    return std::nullopt;
  }
}

void RplidarDevice::read_scan_modes() {
  modes_.clear();
  const auto count = lidar_conf(conf::kScanModeCount, std::nullopt);
  if (!count || count->size() < 2) {
    // Older firmware (A1): no configuration queries, only the standard SCAN.
    const auto rate = request(cmd::kGetSampleRate, {}, ans::kSampleRate, "GET_SAMPLERATE");
    const double us = rate.size() >= 2 ? (rate[0] | (rate[1] << 8)) : 500.0;
    modes_.push_back({0, "Standard", us, 12.0, ans::kMeasurement});
    typical_mode_ = 0;
    return;
  }
  const int n = (*count)[0] | ((*count)[1] << 8);
  for (int id = 0; id < n; ++id) {
    const auto mode_id = static_cast<uint16_t>(id);
    const auto us = lidar_conf(conf::kUsPerSample, mode_id);
    const auto dist = lidar_conf(conf::kMaxDistance, mode_id);
    const auto type = lidar_conf(conf::kAnswerType, mode_id);
    const auto name = lidar_conf(conf::kModeName, mode_id);
    if (!us || us->size() < 4 || !dist || dist->size() < 4 || !type || type->empty() || !name) {
      throw DeviceError(fmt::format("GET_LIDAR_CONF: incomplete description of scan mode {}", id));
    }
    std::string mode_name(name->begin(), std::find(name->begin(), name->end(), uint8_t{0}));
    modes_.push_back({id, mode_name, le32(*us, 0) / 256.0, le32(*dist, 0) / 256.0, (*type)[0]});
  }
  const auto typical = lidar_conf(conf::kTypicalMode, std::nullopt);
  typical_mode_ = typical && typical->size() >= 2 ? ((*typical)[0] | ((*typical)[1] << 8)) : 0;
}

const ScanMode& RplidarDevice::choose_mode() const {
  const std::string wanted = config_.scan_mode;
  for (const auto& m : modes_) {
    if (wanted == "typical" ? m.id == typical_mode_ : m.name == wanted) {
      if (rplidar::scan_frame_size(m.answer_type) == 0) {
        throw DeviceError(
            fmt::format("scan mode '{}' uses answer type 0x{:02X}, which this driver "
                        "does not decode",
                        m.name, m.answer_type));
      }
      return m;
    }
  }
  std::string names;
  for (const auto& m : modes_) names += (names.empty() ? "" : ", ") + m.name;
  throw DeviceError(
      fmt::format("scan_mode '{}' is not offered by this device (it has: {})", wanted, names));
}

void RplidarDevice::start_scan(const ScanMode& mode) {
  if (mode.answer_type == ans::kMeasurement) {
    port_.write_all(rplidar::encode_request(cmd::kScan).data(), 2);
  } else {
    const std::vector<uint8_t> payload{static_cast<uint8_t>(mode.id), 0, 0, 0, 0};
    const auto bytes = rplidar::encode_request(cmd::kExpressScan, payload);
    port_.write_all(bytes.data(), bytes.size());
  }
  const Descriptor d = read_descriptor("start scan");
  if (d.type != mode.answer_type) {
    throw DeviceError(fmt::format("start scan: answer type 0x{:02X} where 0x{:02X} was expected",
                                  d.type, mode.answer_type));
  }
  parser_ = std::make_unique<rplidar::ScanStreamParser>(mode.answer_type);
  rplidar::AssemblerConfig ac;
  ac.range_min = static_cast<float>(config_.range_min);
  ac.range_max = static_cast<float>(std::min(config_.range_max, mode.max_distance_m));
  ac.decimation = config_.decimation;
  ac.min_quality = config_.min_quality;
  ac.sensor = config_.sensor;
  ac.mount = {config_.mount_x, config_.mount_y, config_.mount_theta};
  ac.us_per_sample = mode.us_per_sample;
  assembler_ = std::make_unique<rplidar::ScanAssembler>(ac);
  mode_ = mode;
}

void RplidarDevice::connect() {
  disconnect();
  pending_.clear();
  port_.open(config_.device, config_.baud);
  // A-series USB adapters drive the motor enable from DTR (low = run); a pty has no DTR.
  port_.set_dtr(false);
  try {
    // A device that was scanning may go on for a moment after STOP, and scan bytes can look
    // like an answer: stop, drain, ask; a few times before concluding nothing is there.
    std::vector<uint8_t> health;
    for (int attempt = 1; health.empty(); ++attempt) {
      port_.write_all(rplidar::encode_request(cmd::kStop).data(), 2);
      uint8_t buf[512];
      while (port_.read_some(buf, sizeof(buf), kStopDrainMs) > 0) {
      }
      pending_.clear();
      try {
        health = request(cmd::kGetHealth, {}, ans::kHealth, "GET_HEALTH");
      } catch (const DeviceError& e) {
        if (attempt >= kHealthAttempts) {
          throw DeviceError(
              fmt::format("no RPLIDAR answered on {} ({})", config_.device, e.what()));
        }
      }
    }
    if (health.size() >= 3 && health[0] == 2) {
      port_.write_all(rplidar::encode_request(cmd::kReset).data(), 2);
      throw DeviceError(fmt::format("RPLIDAR on {} reports a hardware error (code {}); sent RESET",
                                    config_.device, health[1] | (health[2] << 8)));
    }
    if (health.size() >= 1 && health[0] == 1) spdlog::warn("RPLIDAR health: warning");
    const auto info = request(cmd::kGetInfo, {}, ans::kDeviceInfo, "GET_INFO");
    if (info.size() < 20) throw DeviceError("GET_INFO: short answer");
    info_ = {info[0], info[2], info[1], info[3], ""};
    for (size_t i = 4; i < 20; ++i) info_.serial += fmt::format("{:02X}", info[i]);
    read_scan_modes();
    const ScanMode mode = choose_mode();
    if (config_.motor_pwm > 0) {
      const auto bytes = rplidar::encode_request(
          cmd::kMotorPwm, le_bytes(static_cast<uint32_t>(config_.motor_pwm), 2));
      port_.write_all(bytes.data(), bytes.size());
    }
    start_scan(mode);
  } catch (...) {
    parser_.reset();
    port_.close();
    throw;
  }
  spdlog::info("RPLIDAR on {}: {}; scan mode {} ({:.1f} us/sample, {:.1f} m)", config_.device,
               describe(info_), mode_.name, mode_.us_per_sample, mode_.max_distance_m);
}

void RplidarDevice::disconnect() {
  if (port_.is_open()) {
    try {
      port_.write_all(rplidar::encode_request(cmd::kStop).data(), 2);
    } catch (const SerialError&) {
      // The device is already gone; nothing to stop.
    }
  }
  parser_.reset();
  assembler_.reset();
  port_.close();
}

void RplidarDevice::read_available(int64_t utime, std::vector<LaserScan>& out) {
  if (!connected()) return;
  uint8_t buf[4096];
  measurements_.clear();
  if (!pending_.empty()) {
    parser_->feed(pending_.data(), pending_.size(), measurements_);
    pending_.clear();
  }
  for (;;) {
    const size_t n = port_.read_some(buf, sizeof(buf), 0);
    if (n == 0) break;
    last_data_utime_ = utime;
    parser_->feed(buf, n, measurements_);
  }
  assembler_->add(measurements_, utime, out);
}

rplidar::StreamStats RplidarDevice::stream_stats() const {
  return parser_ ? parser_->stats() : rplidar::StreamStats{};
}

rplidar::AssemblerStats RplidarDevice::assembler_stats() const {
  return assembler_ ? assembler_->stats() : rplidar::AssemblerStats{};
}

}  // namespace slamnav::lidar
