#include "bridge/mcap_export.hpp"

#include <lcm/lcm-cpp.hpp>

#include <functional>
#include <map>
#include <stdexcept>

#include "bridge/live_view.hpp"
#include "bridge/mcap_writer.hpp"
#include "slamnav/common/lcm_codec.hpp"
#include "slamnav/common/lcm_log.hpp"

namespace slamnav::bridge {

namespace {

using Input = std::function<bool(const lcm::LogEvent&, LiveView&)>;

// Decodes an event as Msg and hands it to the view; false when it is not a Msg.
template <class Msg>
Input input(void (LiveView::*method)(const Msg&)) {
  return [method](const lcm::LogEvent& e, LiveView& view) {
    Msg msg;
    if (!decode_exact(e.data, e.datalen, msg)) return false;
    (view.*method)(msg);
    return true;
  };
}

std::map<std::string, Input> inputs() {
  std::map<std::string, Input> by_channel;
  for_each_input([&](const char* channel, auto method) { by_channel[channel] = input(method); });
  return by_channel;
}

// Every message of a replay goes out: rates far above any log's.
LiveViewConfig unlimited() {
  LiveViewConfig config;
  config.max_map_rate = 1e9;
  config.max_stream_rate = 1e9;
  return config;
}

}  // namespace

McapExportStats export_to_mcap(const std::string& lcm_log, const std::string& mcap_path) {
  LcmLogReader log(lcm_log);
  mcap::Writer writer(mcap_path, "", "slamnav-log");
  std::map<uint32_t, uint16_t> mcap_channel;  // live view channel id -> MCAP channel id
  for (const ServerChannel& c : live_view_channels()) {
    const uint16_t schema =
        writer.add_schema(c.channel.schema_name, c.channel.schema_encoding, c.channel.schema);
    mcap_channel[c.channel.id] = writer.add_channel(schema, c.channel.topic, c.channel.encoding);
  }
  McapExportStats stats;
  uint64_t log_time_ns = 0;
  LiveViewPort port;
  port.send = [&](uint32_t id, uint64_t time_ns, std::string payload) {
    writer.add_message(mcap_channel.at(id), log_time_ns, time_ns, payload);
  };
  port.wanted = [](uint32_t) { return true; };
  port.now_s = [&] { return static_cast<double>(log_time_ns) * 1e-9; };
  LiveView view(unlimited(), port);
  const auto by_channel = inputs();
  while (const lcm::LogEvent* e = log.next()) {
    ++stats.events;
    log_time_ns = static_cast<uint64_t>(std::max<int64_t>(e->timestamp, 0)) * 1000;
    const auto in = by_channel.find(e->channel);
    if (in == by_channel.end()) {
      ++stats.ignored;
      continue;
    }
    try {
      if (!in->second(*e, view)) ++stats.undecodable;
    } catch (const std::invalid_argument&) {
      ++stats.undecodable;  // a message the view refuses (an oversized grid, say)
    }
  }
  if (stats.events == 0)
    throw std::runtime_error(lcm_log + ": no LCM event could be read (empty or not an LCM log)");
  writer.close();
  stats.messages = writer.messages();
  stats.damage_note = log.damage_note();
  return stats;
}

}  // namespace slamnav::bridge
