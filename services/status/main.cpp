// slamnav-status: shows the service_status_t of every slamnav process on the LCM network.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "slamnav/common/channels.hpp"
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/common/time_units.hpp"
#include "status_board.hpp"

namespace {

void print_table(const slamnav::status::StatusBoard& board) {
  for (const auto& line : board.render(slamnav::monotonic_us())) std::printf("%s\n", line.c_str());
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-status", [&] {
    CLI::App app{"Show the health of every slamnav service (service_status_t on SERVICE_STATUS)"};
    slamnav::ServiceOptions options;
    slamnav::add_service_options(app, options);
    options.log_level = "warn";
    double once_after = 0.0;
    app.add_option("--once", once_after,
                   "collect statuses for this many seconds, print one table and exit "
                   "(exit code 1 when no service answered)");
    slamnav::parse_options(app, argc, argv);

    auto config = slamnav::start_service<slamnav::status::StatusConfig>("status", options);
    slamnav::status::StatusBoard board(config);
    slamnav::LcmNode node("status", slamnav::resolve_lcm_url(options.lcm_url));
    slamnav::LcmNode::install_signal_handlers();
    node.subscribe<slamnav::service_status_t>(slamnav::channels::kServiceStatus,
                                              [&](const slamnav::service_status_t& s) {
                                                if (s.name != node.name())
                                                  board.update(s, slamnav::monotonic_us());
                                              });

    if (once_after > 0.0) {
      const int64_t end = slamnav::monotonic_us() + slamnav::to_microseconds(once_after);
      while (slamnav::monotonic_us() < end && node.spin_once(50)) {
      }
      print_table(board);
      return board.size() > 0 ? 0 : 1;
    }
    // Printing uses the wall clock on purpose: this is a monitor for people.
    int64_t next_print = slamnav::monotonic_us();
    while (node.spin_once(50)) {
      if (slamnav::monotonic_us() >= next_print) {
        print_table(board);
        next_print += slamnav::to_microseconds(config.print_period);
      }
    }
    return 0;
  });
}
