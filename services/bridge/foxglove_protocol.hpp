#pragma once
// The Foxglove WebSocket protocol, v1 (subprotocol "foxglove.websocket.v1"): the server's
// JSON messages, the binary Message Data frame, and the parsing of what a client sends.
// Pure functions with the wire constants named once, shared by the server and the tests'
// client. Spec: github.com/foxglove/ws-protocol, docs/spec.md.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamnav::bridge {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";
// Binary opcodes: server -> client Message Data, client -> server Client Message Data.
inline constexpr uint8_t kOpMessageData = 0x01;
inline constexpr uint8_t kOpClientMessageData = 0x01;
inline constexpr size_t kMessageDataHeaderBytes = 1 + 4 + 8;  // opcode, subscription, time
inline constexpr size_t kClientDataHeaderBytes = 1 + 4;       // opcode, channel
// Status levels.
inline constexpr int kStatusInfo = 0;
inline constexpr int kStatusWarning = 1;
inline constexpr int kStatusError = 2;

// What the client sent is not the protocol; the message says which field and why.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A channel the server advertises (or a client advertises, for clientPublish).
struct Channel {
  uint32_t id = 0;
  std::string topic;
  std::string encoding;         // "json"
  std::string schema_name;      // e.g. "foxglove.Grid"
  std::string schema;           // a JSON schema, as text
  std::string schema_encoding;  // "jsonschema"; "" when the client gives none
};

struct Subscription {
  uint32_t id = 0;
  uint32_t channel_id = 0;
};

// One text message from a client. Only the ops this server supports are parsed; any other op
// is a ProtocolError naming it.
struct ClientRequest {
  enum class Op { kSubscribe, kUnsubscribe, kAdvertise, kUnadvertise };
  Op op = Op::kSubscribe;
  std::vector<Subscription> subscriptions;  // kSubscribe
  std::vector<uint32_t> ids;      // kUnsubscribe: subscription ids; kUnadvertise: channels
  std::vector<Channel> channels;  // kAdvertise
};

// A binary Client Message Data frame.
struct ClientMessage {
  uint32_t channel_id = 0;
  std::string payload;
};

std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::vector<std::string>& supported_encodings,
                        const std::string& session_id);
std::string advertise(const std::vector<Channel>& channels);
std::string status(int level, const std::string& message);
// Opcode, subscription id and receive time (ns) little-endian, then the payload.
std::string message_data(uint32_t subscription_id, uint64_t time_ns, const std::string& payload);

// Throws ProtocolError for text that is not a JSON object, an unknown op, or a field missing
// or of the wrong type.
ClientRequest parse_client_text(const std::string& text);
// Throws ProtocolError for a frame shorter than its header or with another opcode.
ClientMessage parse_client_binary(const std::string& bytes);

// A client's reading of a Message Data frame (the tests' client uses it). Throws
// ProtocolError as parse_client_binary does.
struct MessageData {
  uint32_t subscription_id = 0;
  uint64_t time_ns = 0;
  std::string payload;
};
MessageData parse_message_data(const std::string& bytes);

}  // namespace slamnav::bridge
