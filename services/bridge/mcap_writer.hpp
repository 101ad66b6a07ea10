#pragma once
// A writer of MCAP files (mcap.dev/spec, version 0): the magic, a Header, then Schema, Channel
// and Message records, and at the end DataEnd, a Footer with no summary, and the magic again.
// No chunks, no index: a reader reads the file front to back (Foxglove and Lichtblick do).
// There is no Debian package for MCAP; this is the part of the format slamnav needs.
#include <cstdint>
#include <fstream>
#include <string>

namespace slamnav::bridge::mcap {

inline constexpr char kMagic[] = "\x89MCAP0\r\n";  // 8 bytes
inline constexpr size_t kMagicBytes = 8;
// Record opcodes.
inline constexpr uint8_t kOpHeader = 0x01;
inline constexpr uint8_t kOpFooter = 0x02;
inline constexpr uint8_t kOpSchema = 0x03;
inline constexpr uint8_t kOpChannel = 0x04;
inline constexpr uint8_t kOpMessage = 0x05;
inline constexpr uint8_t kOpDataEnd = 0x0F;

class Writer {
 public:
  // Creates `path`; throws std::runtime_error naming it when it cannot.
  Writer(const std::string& path, const std::string& profile, const std::string& library);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids start at 1 (0 is "no schema" in the format).
  uint16_t add_schema(const std::string& name, const std::string& encoding,
                      const std::string& data);
  uint16_t add_channel(uint16_t schema_id, const std::string& topic,
                       const std::string& message_encoding);
  // Times in nanoseconds: when it was logged and when it was published.
  void add_message(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns,
                   const std::string& data);
  // Writes the end records and closes; throws std::runtime_error naming the file when a write
  // failed. The destructor closes too, but cannot report.
  void close();

  uint64_t messages() const { return messages_; }

 private:
  void record(uint8_t opcode, const std::string& content);

  std::string path_;
  std::ofstream out_;
  uint16_t next_schema_ = 1;
  uint16_t next_channel_ = 1;
  uint32_t sequence_ = 0;
  uint64_t messages_ = 0;
  bool closed_ = false;
};

}  // namespace slamnav::bridge::mcap
