#pragma once
/// \file An in-process transport: endpoints on one bus, delivery at once, the topics' durability
/// kept (a transient-local sender's history reaches endpoints connected later). For tests,
/// benchmarks and single-process deployments; single-threaded.

#include <memory>
#include <vector>

#include "linecrew/dds/transport.hpp"

namespace linecrew::dds {

class MemoryEndpoint;

/// The bus. Endpoints must not outlive it.
class MemoryBus {
 public:
  MemoryBus() = default;
  MemoryBus(const MemoryBus&) = delete;
  MemoryBus& operator=(const MemoryBus&) = delete;
  ~MemoryBus();

  /// A new endpoint; what transient-local senders already sent on topics it hears is in its
  /// first poll.
  std::unique_ptr<Transport> connect(Endpoints endpoints);

 private:
  friend class MemoryEndpoint;
  std::vector<MemoryEndpoint*> endpoints_;
};

}  // namespace linecrew::dds
