#include "bridge/mcap_writer.hpp"

#include <stdexcept>

#include "bridge/little_endian.hpp"

namespace slamnav::bridge::mcap {

namespace {

// Strings and byte arrays: prefixed by their uint32 length.
void put_string(std::string& out, const std::string& s) {
  put_le(out, s.size(), 4);
  out += s;
}

}  // namespace

Writer::Writer(const std::string& path, const std::string& profile, const std::string& library)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(path + ": cannot create the MCAP file");
  out_.write(kMagic, kMagicBytes);
  std::string header;
  put_string(header, profile);
  put_string(header, library);
  record(kOpHeader, header);
}

Writer::~Writer() {
  if (closed_) return;
  try {
    close();
  } catch (const std::exception&) {
  }
}

uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                            const std::string& data) {
  std::string content;
  put_le(content, next_schema_, 2);
  put_string(content, name);
  put_string(content, encoding);
  put_string(content, data);
  record(kOpSchema, content);
  return next_schema_++;
}

uint16_t Writer::add_channel(uint16_t schema_id, const std::string& topic,
                             const std::string& message_encoding) {
  std::string content;
  put_le(content, next_channel_, 2);
  put_le(content, schema_id, 2);
  put_string(content, topic);
  put_string(content, message_encoding);
  put_le(content, 0, 4);  // metadata: an empty map (its byte length)
  record(kOpChannel, content);
  return next_channel_++;
}

void Writer::add_message(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns,
                         const std::string& data) {
  std::string content;
  content.reserve(22 + data.size());
  put_le(content, channel_id, 2);
  put_le(content, sequence_++, 4);
  put_le(content, log_time_ns, 8);
  put_le(content, publish_time_ns, 8);
  content += data;  // the rest of the record, no length prefix
  record(kOpMessage, content);
  ++messages_;
}

void Writer::close() {
  if (closed_) return;
  closed_ = true;
  std::string data_end;
  put_le(data_end, 0, 4);  // data section CRC: 0 = not computed
  record(kOpDataEnd, data_end);
  std::string footer;
  put_le(footer, 0, 8);  // summary start: no summary section
  put_le(footer, 0, 8);  // summary offset start
  put_le(footer, 0, 4);  // summary CRC
  record(kOpFooter, footer);
  out_.write(kMagic, kMagicBytes);
  out_.close();
  if (!out_) throw std::runtime_error(path_ + ": writing the MCAP file failed");
}

void Writer::record(uint8_t opcode, const std::string& content) {
  std::string prefix(1, static_cast<char>(opcode));
  put_le(prefix, content.size(), 8);
  out_.write(prefix.data(), static_cast<std::streamsize>(prefix.size()));
  out_.write(content.data(), static_cast<std::streamsize>(content.size()));
}

}  // namespace slamnav::bridge::mcap
