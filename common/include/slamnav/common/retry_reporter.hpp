#pragma once
// For services that keep retrying a device: report a failure once per distinct reason (the
// retry goes on quietly), and mark the service OK again when it succeeds.
#include <string>

#include "slamnav/common/lcm_node.hpp"

namespace slamnav {

class RetryReporter {
 public:
  void failed(LcmNode& node, const std::string& reason) {
    node.set_state(service_status_t::STATE_ERROR);
    if (reason != last_) node.report_error(reason + "; retrying");
    last_ = reason;
  }
  void succeeded(LcmNode& node) {
    node.set_state(service_status_t::STATE_OK);
    last_.clear();
  }

 private:
  std::string last_;
};

}  // namespace slamnav
