#pragma once
// TopicReader<Msg>: takes one strider message type from its DDS topic (topics.h lists them:
// CommandReader, FaultReader).
#include <cstdint>

#include "daemon/telemetry/detail/endpoint.h"

namespace strider::dds {

class DdsDomain;

/// Reader of a strider message (topics.h). Construction throws std::runtime_error; the rest
/// never throws.
template <class Msg>
class TopicReader {
 public:
  /// history_depth > 0: keep this many samples per writer on a keep-last topic (state,
  /// controller, timing) instead of the topic's 1, so a reader taking every few ms loses
  /// nothing (best effort: only the wire may still drop). Ignored on keep-all topics.
  explicit TopicReader(const DdsDomain& domain, int history_depth = 0);

  /// Takes up to max received messages into out[0..max), oldest first (per writer in write
  /// order). Never blocks; no heap allocation in strider code (samples are preallocated).
  /// Returns the number stored (data only, not instance-state notifications), -1 on a DDS
  /// error. Contents are not validated here (ranges, NaN: the consumer's job).
  int take(Msg* out, int max);
  /// Blocks until at least n writers are matched (subscription matched); false on timeout.
  bool wait_for_writers(int n, double timeout_s);
  /// Writers matched now; -1 on a DDS error. Drops when a writer's process goes away.
  int matched_writers() const;
  /// Blocks until a message can be taken or timeout_s passes (false). Not for real-time threads.
  bool wait_for_data(double timeout_s);
  /// Samples dropped because they could not be represented (e.g. an OperatorCommand mode
  /// outside CommandMode); monotonic.
  std::uint64_t rejected() const { return rejected_; }

 private:
  detail::ReaderEndpoint endpoint_;
  std::uint64_t rejected_ = 0;
};

}  // namespace strider::dds
