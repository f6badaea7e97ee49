#pragma once
// Unit tests that create DDS participants keep Cyclone on loopback (unicast to 127.0.0.1, no
// multicast) and on a domain of their own, so parallel runs do not hear each other.

#include <unistd.h>

#include <cstdint>
#include <cstdlib>

#include "linecrew/dds/cyclone_transport.hpp"

namespace linecrew::testing {

/// Sets CYCLONEDDS_URI to the loopback configuration (once, before the first participant) and
/// returns this process's test domain id.
inline std::uint32_t loopback_domain() {
  static const std::uint32_t domain = [] {
    setenv("CYCLONEDDS_URI", dds::loopback_config(16).c_str(), 1);
    return 1 + static_cast<std::uint32_t>(getpid()) % 200;
  }();
  return domain;
}

}  // namespace linecrew::testing
