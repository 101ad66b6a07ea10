#include "bridge/foxglove_protocol.hpp"

#include <gtest/gtest.h>

#include <random>

namespace slamnav::bridge {
namespace {

using nlohmann::json;

TEST(FoxgloveProtocol, MessageDataIsOpcodeSubscriptionAndTimeLittleEndianThenThePayload) {
  const std::string frame = message_data(0x04030201, 0x0807060504030201ull, "abc");
  ASSERT_EQ(frame.size(), kMessageDataHeaderBytes + 3);
  EXPECT_EQ(static_cast<uint8_t>(frame[0]), kOpMessageData);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(frame[1 + i], i + 1);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(frame[5 + i], i + 1);
  const MessageData back = parse_message_data(frame);
  EXPECT_EQ(back.subscription_id, 0x04030201u);
  EXPECT_EQ(back.time_ns, 0x0807060504030201ull);
  EXPECT_EQ(back.payload, "abc");
}

TEST(FoxgloveProtocol, ServerMessagesCarryTheirOpAndFields) {
  const json info = json::parse(server_info("s", {"clientPublish"}, {"json"}, "7"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["capabilities"], json::array({"clientPublish"}));
  EXPECT_EQ(info["supportedEncodings"], json::array({"json"}));
  const json ad = json::parse(advertise({{3, "MAP", "json", "foxglove.Grid", "{}", "jsonschema"}}));
  EXPECT_EQ(ad["op"], "advertise");
  ASSERT_EQ(ad["channels"].size(), 1u);
  EXPECT_EQ(ad["channels"][0]["id"], 3);
  EXPECT_EQ(ad["channels"][0]["schemaName"], "foxglove.Grid");
  EXPECT_EQ(ad["channels"][0]["schemaEncoding"], "jsonschema");
  EXPECT_EQ(json::parse(status(kStatusError, "bad"))["level"], kStatusError);
}

TEST(FoxgloveProtocol, ClientRequestsAreParsed) {
  const auto sub = parse_client_text(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})");
  EXPECT_EQ(sub.op, ClientRequest::Op::kSubscribe);
  ASSERT_EQ(sub.subscriptions.size(), 2u);
  EXPECT_EQ(sub.subscriptions[1].id, 1u);
  EXPECT_EQ(sub.subscriptions[1].channel_id, 5u);
  const auto unsub = parse_client_text(R"({"op":"unsubscribe","subscriptionIds":[0,1]})");
  EXPECT_EQ(unsub.op, ClientRequest::Op::kUnsubscribe);
  EXPECT_EQ(unsub.ids, (std::vector<uint32_t>{0, 1}));
  const auto ad = parse_client_text(
      R"({"op":"advertise","channels":[{"id":2,"topic":"T","encoding":"json","schemaName":"S"}]})");
  ASSERT_EQ(ad.channels.size(), 1u);
  EXPECT_EQ(ad.channels[0].topic, "T");
  EXPECT_EQ(ad.channels[0].schema, "");
  EXPECT_EQ(parse_client_text(R"({"op":"unadvertise","channelIds":[2]})").ids,
            std::vector<uint32_t>{2});
  const auto data = parse_client_binary(std::string("\x01\x02\x00\x00\x00{}", 7));
  EXPECT_EQ(data.channel_id, 2u);
  EXPECT_EQ(data.payload, "{}");
}

void expect_refused(const std::string& text, const std::string& words) {
  try {
    parse_client_text(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(FoxgloveProtocol, AMalformedRequestIsRefusedNamingWhatIsWrong) {
  expect_refused("not json", "not JSON");
  expect_refused("[1]", "not a JSON object");
  expect_refused(R"({"subscriptions":[]})", "'op' is missing");
  expect_refused(R"({"op":"getParameters"})", "'getParameters' is not supported");
  expect_refused(R"({"op":"subscribe"})", "'subscriptions' is missing");
  expect_refused(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})", "'id'");
  expect_refused(R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
                 "unsigned 32-bit");
  expect_refused(R"({"op":"unsubscribe","subscriptionIds":["a"]})", "subscriptionIds");
  expect_refused(R"({"op":"advertise","channels":[{"id":1,"topic":2}]})",
                 "'topic' must be a string");
  EXPECT_THROW(parse_client_binary("\x01\x02"), ProtocolError);
  EXPECT_THROW(parse_client_binary(std::string("\x02\0\0\0\0", 5)), ProtocolError);
  EXPECT_THROW(parse_message_data(std::string(12, '\x01')), ProtocolError);
}

// Property: whatever bytes a client sends, the parsers either accept them or throw
// ProtocolError; nothing else escapes (the server answers a ProtocolError with a status).
TEST(FoxgloveProtocol, RandomBytesAndMutatedRequestsOnlyEverGiveProtocolErrors) {
  std::mt19937 rng(7);
  const std::vector<std::string> seeds = {
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3}]})",
      R"({"op":"unsubscribe","subscriptionIds":[0,1]})",
      R"({"op":"advertise","channels":[{"id":2,"topic":"T","encoding":"json","schemaName":"S"}]})"};
  for (int i = 0; i < 20000; ++i) {
    std::string bytes = seeds[rng() % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) bytes[rng() % bytes.size()] = static_cast<char>(rng() % 256);
    if (i % 3 == 0) bytes.resize(rng() % (bytes.size() + 1));
    try {
      parse_client_text(bytes);
    } catch (const ProtocolError&) {
    }
    try {
      parse_client_binary(bytes);
    } catch (const ProtocolError&) {
    }
  }
}

}  // namespace
}  // namespace slamnav::bridge
