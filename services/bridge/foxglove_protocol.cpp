#include "bridge/foxglove_protocol.hpp"

#include "bridge/little_endian.hpp"

namespace slamnav::bridge {

using nlohmann::json;

namespace {

const json& field(const json& object, const char* key, const char* where) {
  const auto it = object.find(key);
  if (it == object.end())
    throw ProtocolError(std::string(where) + ": field '" + key + "' is missing");
  return *it;
}

uint32_t id_field(const json& object, const char* key, const char* where) {
  const json& value = field(object, key, where);
  if (!value.is_number_unsigned() || value.get<uint64_t>() > UINT32_MAX)
    throw ProtocolError(std::string(where) + ": '" + key + "' must be an unsigned 32-bit number");
  return value.get<uint32_t>();
}

std::string string_field(const json& object, const char* key, const char* where,
                         bool required = true) {
  const auto it = object.find(key);
  if (it == object.end()) {
    if (required) throw ProtocolError(std::string(where) + ": field '" + key + "' is missing");
    return "";
  }
  if (!it->is_string())
    throw ProtocolError(std::string(where) + ": '" + key + "' must be a string");
  return it->get<std::string>();
}

const json& array_field(const json& object, const char* key, const char* where) {
  const json& value = field(object, key, where);
  if (!value.is_array())
    throw ProtocolError(std::string(where) + ": '" + key + "' must be an array");
  return value;
}

std::vector<uint32_t> id_array(const json& object, const char* key, const char* where) {
  std::vector<uint32_t> ids;
  for (const json& value : array_field(object, key, where)) {
    if (!value.is_number_unsigned() || value.get<uint64_t>() > UINT32_MAX)
      throw ProtocolError(std::string(where) + ": '" + key + "' must hold unsigned 32-bit numbers");
    ids.push_back(value.get<uint32_t>());
  }
  return ids;
}

Channel client_channel(const json& object) {
  if (!object.is_object()) throw ProtocolError("advertise: each channel must be an object");
  Channel channel;
  channel.id = id_field(object, "id", "advertise");
  channel.topic = string_field(object, "topic", "advertise");
  channel.encoding = string_field(object, "encoding", "advertise");
  channel.schema_name = string_field(object, "schemaName", "advertise");
  channel.schema = string_field(object, "schema", "advertise", false);
  channel.schema_encoding = string_field(object, "schemaEncoding", "advertise", false);
  return channel;
}

void check_binary_header(const std::string& bytes, size_t header_bytes, uint8_t expected_opcode) {
  if (bytes.size() < header_bytes)
    throw ProtocolError("binary message of " + std::to_string(bytes.size()) +
                        " bytes is shorter than its header");
  const auto opcode = static_cast<uint8_t>(bytes[0]);
  if (opcode != expected_opcode)
    throw ProtocolError("binary opcode " + std::to_string(opcode) + " is not supported here");
}

}  // namespace

std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::vector<std::string>& supported_encodings,
                        const std::string& session_id) {
  json message = {{"op", "serverInfo"},
                  {"name", name},
                  {"capabilities", capabilities},
                  {"sessionId", session_id}};
  if (!supported_encodings.empty()) message["supportedEncodings"] = supported_encodings;
  return message.dump();
}

std::string advertise(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const Channel& c : channels) {
    json entry = {{"id", c.id},
                  {"topic", c.topic},
                  {"encoding", c.encoding},
                  {"schemaName", c.schema_name},
                  {"schema", c.schema}};
    if (!c.schema_encoding.empty()) entry["schemaEncoding"] = c.schema_encoding;
    list.push_back(std::move(entry));
  }
  return json{{"op", "advertise"}, {"channels", std::move(list)}}.dump();
}

std::string status(int level, const std::string& message) {
  return json{{"op", "status"}, {"level", level}, {"message", message}}.dump(
      -1, ' ', false, json::error_handler_t::replace);
}

std::string message_data(uint32_t subscription_id, uint64_t time_ns, const std::string& payload) {
  std::string frame;
  frame.reserve(kMessageDataHeaderBytes + payload.size());
  frame.push_back(static_cast<char>(kOpMessageData));
  put_le(frame, subscription_id, 4);
  put_le(frame, time_ns, 8);
  frame += payload;
  return frame;
}

ClientRequest parse_client_text(const std::string& text) {
  const json message = json::parse(text, nullptr, false);
  if (message.is_discarded()) throw ProtocolError("text message is not JSON");
  if (!message.is_object()) throw ProtocolError("text message is not a JSON object");
  const std::string op = string_field(message, "op", "text message");
  ClientRequest request;
  if (op == "subscribe") {
    request.op = ClientRequest::Op::kSubscribe;
    for (const json& s : array_field(message, "subscriptions", "subscribe")) {
      if (!s.is_object()) throw ProtocolError("subscribe: each subscription must be an object");
      request.subscriptions.push_back(
          {id_field(s, "id", "subscribe"), id_field(s, "channelId", "subscribe")});
    }
  } else if (op == "unsubscribe") {
    request.op = ClientRequest::Op::kUnsubscribe;
    request.ids = id_array(message, "subscriptionIds", "unsubscribe");
  } else if (op == "advertise") {
    request.op = ClientRequest::Op::kAdvertise;
    for (const json& c : array_field(message, "channels", "advertise"))
      request.channels.push_back(client_channel(c));
  } else if (op == "unadvertise") {
    request.op = ClientRequest::Op::kUnadvertise;
    request.ids = id_array(message, "channelIds", "unadvertise");
  } else {
    throw ProtocolError("op '" + op + "' is not supported by this server");
  }
  return request;
}

ClientMessage parse_client_binary(const std::string& bytes) {
  check_binary_header(bytes, kClientDataHeaderBytes, kOpClientMessageData);
  return {static_cast<uint32_t>(get_le(bytes, 1, 4)), bytes.substr(kClientDataHeaderBytes)};
}

MessageData parse_message_data(const std::string& bytes) {
  check_binary_header(bytes, kMessageDataHeaderBytes, kOpMessageData);
  return {static_cast<uint32_t>(get_le(bytes, 1, 4)), get_le(bytes, 5, 8),
          bytes.substr(kMessageDataHeaderBytes)};
}

}  // namespace slamnav::bridge
