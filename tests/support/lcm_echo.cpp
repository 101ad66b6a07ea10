// Test helper process: every velocity_command_t received on --in is published again on --out
// with source "echo". Exits 0 on SIGTERM, which the multi-process test also checks.
#include "slamnav/common/lcm_node.hpp"
#include "slamnav/common/service.hpp"
#include "slamnav/velocity_command_t.hpp"

int main(int argc, char** argv) {
  return slamnav::run_guarded("slamnav-test-echo", [&] {
    CLI::App app{"LCM echo for tests"};
    slamnav::ServiceOptions options;
    slamnav::add_service_options(app, options);
    std::string in_channel = "ECHO_IN";
    std::string out_channel = "ECHO_OUT";
    app.add_option("--in", in_channel);
    app.add_option("--out", out_channel);
    app.parse(argc, argv);
    slamnav::init_logging("echo", options.log_level);

    slamnav::LcmNode node("echo", slamnav::resolve_lcm_url(options.lcm_url));
    slamnav::LcmNode::install_signal_handlers();
    node.subscribe<slamnav::velocity_command_t>(in_channel,
                                                [&](const slamnav::velocity_command_t& m) {
                                                  slamnav::velocity_command_t reply = m;
                                                  reply.source = "echo";
                                                  node.publish(out_channel, reply);
                                                });
    return node.run();
  });
}
