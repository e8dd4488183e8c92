#pragma once
// TopicWriter<Msg>: publishes one strider message type on its DDS topic. The topic name,
// IDL type and QoS come with the message type (topics.h lists them).
#include "daemon/telemetry/detail/endpoint.h"

namespace strider::dds {

class DdsDomain;

/// Writer of a strider message (topics.h). Construction throws std::runtime_error;
/// the rest never throws. Not real-time safe (DDS locks; write may block, see write).
template <class Msg>
class TopicWriter {
 public:
  explicit TopicWriter(const DdsDomain& domain);

  /// Publishes one message (text fields cut to their bound if unterminated). False on a DDS
  /// error, including a reliable reader so far behind that the write blocked for 100 ms.
  bool write(const Msg& msg);
  /// Blocks until at least n readers are matched (publication matched); false on timeout.
  bool wait_for_readers(int n, double timeout_s);
  /// Readers matched now; -1 on a DDS error.
  int matched_readers() const;
  /// Blocks until every matched reader acknowledged everything written; false on timeout.
  /// Call before a writer process exits so its last messages are not lost with it.
  bool wait_for_acks(double timeout_s);

 private:
  detail::WriterEndpoint endpoint_;
};

}  // namespace strider::dds
