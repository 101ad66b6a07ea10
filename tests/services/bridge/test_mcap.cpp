#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "bridge/live_view.hpp"
#include "bridge/mcap_export.hpp"
#include "bridge/mcap_writer.hpp"
#include "slamnav/common/channels.hpp"
#include "slamnav/common/grid_message.hpp"
#include "slamnav/common/lcm_codec.hpp"

namespace slamnav::bridge {
namespace {

// The test's own reading of an MCAP file, from the specification: the magic at both ends and
// the records between, each an opcode, a uint64 length and its content.
struct McapFile {
  struct Message {
    uint16_t channel;
    uint32_t sequence;
    uint64_t log_time, publish_time;
    std::string data;
  };
  std::vector<uint8_t> opcodes;
  std::map<uint16_t, std::string> schema_names;
  std::map<uint16_t, std::string> topics;  // by channel id
  std::map<uint16_t, uint16_t> schema_of_channel;
  std::vector<Message> messages;
  std::string profile, library;

  std::vector<Message> on(const std::string& topic) const {
    std::vector<Message> out;
    for (const auto& m : messages)
      if (topics.at(m.channel) == topic) out.push_back(m);
    return out;
  }
};

class Cursor {
 public:
  Cursor(const std::string& bytes, size_t at, size_t end) : b_(bytes), at_(at), end_(end) {}
  uint64_t uint(int bytes) {
    if (at_ + bytes > end_) throw std::runtime_error("record overrun");
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i)
      v |= static_cast<uint64_t>(static_cast<uint8_t>(b_[at_ + i])) << (8 * i);
    at_ += bytes;
    return v;
  }
  std::string string() {
    const auto n = uint(4);
    if (at_ + n > end_) throw std::runtime_error("string overrun");
    std::string s = b_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::string rest() { return b_.substr(at_, end_ - at_); }

 private:
  const std::string& b_;
  size_t at_, end_;
};

McapFile read_mcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string magic(mcap::kMagic, mcap::kMagicBytes);
  EXPECT_GE(bytes.size(), 2 * mcap::kMagicBytes);
  EXPECT_EQ(bytes.substr(0, 8), magic);
  EXPECT_EQ(bytes.substr(bytes.size() - 8), magic);
  McapFile f;
  size_t at = 8;
  while (at < bytes.size() - 8) {
    Cursor head(bytes, at, bytes.size());
    const auto opcode = static_cast<uint8_t>(head.uint(1));
    const auto length = head.uint(8);
    const size_t start = at + 9;
    Cursor c(bytes, start, start + length);
    f.opcodes.push_back(opcode);
    if (opcode == mcap::kOpHeader) {
      f.profile = c.string();
      f.library = c.string();
    } else if (opcode == mcap::kOpSchema) {
      const auto id = static_cast<uint16_t>(c.uint(2));
      f.schema_names[id] = c.string();
    } else if (opcode == mcap::kOpChannel) {
      const auto id = static_cast<uint16_t>(c.uint(2));
      f.schema_of_channel[id] = static_cast<uint16_t>(c.uint(2));
      f.topics[id] = c.string();
      EXPECT_EQ(c.string(), "json");
      EXPECT_EQ(c.uint(4), 0u);  // no metadata
    } else if (opcode == mcap::kOpMessage) {
      McapFile::Message m;
      m.channel = static_cast<uint16_t>(c.uint(2));
      m.sequence = static_cast<uint32_t>(c.uint(4));
      m.log_time = c.uint(8);
      m.publish_time = c.uint(8);
      m.data = c.rest();
      f.messages.push_back(std::move(m));
    }
    at = start + length;
  }
  EXPECT_EQ(at, bytes.size() - 8) << "the last record runs into the closing magic";
  return f;
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "/" + name;
}

TEST(McapWriter, WritesTheMagicHeaderSchemasChannelsMessagesAndTheEndRecords) {
  const std::string path = temp_path("writer.mcap");
  {
    mcap::Writer w(path, "", "test");
    const uint16_t s = w.add_schema("foxglove.Grid", "jsonschema", "{}");
    const uint16_t c = w.add_channel(s, "MAP_VISUAL", "json");
    w.add_message(c, 10, 5, R"({"a":1})");
    w.add_message(c, 20, 15, R"({"a":2})");
    w.close();
    EXPECT_EQ(w.messages(), 2u);
  }
  const McapFile f = read_mcap(path);
  EXPECT_EQ(f.library, "test");
  EXPECT_EQ(f.opcodes.front(), mcap::kOpHeader);
  ASSERT_GE(f.opcodes.size(), 2u);
  EXPECT_EQ(f.opcodes[f.opcodes.size() - 2], mcap::kOpDataEnd);
  EXPECT_EQ(f.opcodes.back(), mcap::kOpFooter);
  EXPECT_EQ(f.schema_names.at(1), "foxglove.Grid");
  EXPECT_EQ(f.topics.at(1), "MAP_VISUAL");
  ASSERT_EQ(f.messages.size(), 2u);
  EXPECT_EQ(f.messages[1].sequence, 1u);
  EXPECT_EQ(f.messages[1].log_time, 20u);
  EXPECT_EQ(f.messages[1].publish_time, 15u);
  EXPECT_EQ(f.messages[1].data, R"({"a":2})");
}

TEST(McapWriter, AFileThatCannotBeCreatedIsNamed) {
  try {
    mcap::Writer w("/nonexistent-dir/x.mcap", "", "test");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.mcap"), std::string::npos);
  }
}

template <class Msg>
void log_event(lcm::LogFile& log, const std::string& channel, int64_t utime, const Msg& msg) {
  write_log_event(log, channel, utime, msg, "run.lcm");
}

TEST(McapExport, ARecordedRunBecomesTheLiveViewsTopicsWithItsTimesAndBadEventsAreCounted) {
  const std::string lcm_path = temp_path("run.lcm");
  {
    lcm::LogFile log(lcm_path, "w");
    OccupancyMap map(GridGeometry(0.1, {0.0, 0.0}, 4, 4), kCellUnknown);
    log_event(log, channels::kMapVisual, 1'000'000, to_message(map, "visual", 900'000));
    log_event(log, channels::kMapVisual, 2'000'000, to_message(map, "visual", 1'900'000));
    map.cells()[3] = kCellOccupied;
    log_event(log, channels::kMapVisual, 3'000'000, to_message(map, "visual", 2'900'000));
    pose_estimate_t pose{};
    for (int i = 0; i < 5; ++i) {
      pose.utime = 1'000'000 + i * 100'000;  // 10 Hz: all of them, no rate limit offline
      pose.x = i;
      log_event(log, channels::kPoseEstimate, pose.utime + 5'000, pose);
    }
    log_event(log, channels::kLidarScan, 3'100'000, pose);  // not a laser_scan_t
    log_event(log, "SOMETHING_ELSE", 3'200'000, pose);
  }
  const std::string mcap_path = temp_path("run.mcap");
  const McapExportStats stats = export_to_mcap(lcm_path, mcap_path);
  EXPECT_EQ(stats.events, 10u);
  EXPECT_EQ(stats.undecodable, 1u);
  EXPECT_EQ(stats.ignored, 1u);
  const McapFile f = read_mcap(mcap_path);
  EXPECT_EQ(f.topics.size(), live_view_channels().size());
  const auto maps = f.on(channels::kMapVisual);
  ASSERT_EQ(maps.size(), 2u);  // the second was unchanged
  EXPECT_EQ(maps[0].log_time, 1'000'000'000u);
  EXPECT_EQ(maps[0].publish_time, 900'000'000u);
  EXPECT_EQ(maps[1].publish_time, 2'900'000'000u);
  EXPECT_EQ(f.schema_names.at(f.schema_of_channel.at(maps[0].channel)), "foxglove.Grid");
  const auto poses = f.on(channels::kPoseEstimate);
  ASSERT_EQ(poses.size(), 5u);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(poses[4].data)["pose"]["position"]["x"], 4.0);
  EXPECT_EQ(f.on("TF").size(), 5u);
  EXPECT_EQ(stats.messages, f.messages.size());
}

TEST(McapExport, AMissingOrEmptyLogIsAnErrorNamingIt) {
  EXPECT_THROW(export_to_mcap(temp_path("missing.lcm"), temp_path("x.mcap")), std::runtime_error);
  const std::string empty = temp_path("empty.lcm");
  std::ofstream(empty).close();
  try {
    export_to_mcap(empty, temp_path("y.mcap"));
    FAIL() << "an empty log was exported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(empty), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace slamnav::bridge
