#include "daemon/telemetry/topic_writer.h"

#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/detail/topic_traits.h"

namespace strider::dds {

template <class Msg>
TopicWriter<Msg>::TopicWriter(const DdsDomain& domain)
    : endpoint_(domain.participant(), detail::TopicTraits<Msg>::type(), detail::TopicTraits<Msg>::kName,
                detail::TopicTraits<Msg>::kQos) {}

template <class Msg>
bool TopicWriter<Msg>::write(const Msg& msg) {
  typename detail::TopicTraits<Msg>::CType c{};
  detail::to_c(msg, c);
  return endpoint_.write(&c);
}

template <class Msg>
bool TopicWriter<Msg>::wait_for_readers(int n, double timeout_s) {
  return endpoint_.wait_for_readers(n, timeout_s);
}

template <class Msg>
int TopicWriter<Msg>::matched_readers() const {
  return endpoint_.matched_readers();
}

template <class Msg>
bool TopicWriter<Msg>::wait_for_acks(double timeout_s) {
  return endpoint_.wait_for_acks(timeout_s);
}

template class TopicWriter<OperatorCommandMsg>;
template class TopicWriter<FaultEventMsg>;
template class TopicWriter<RobotStateMsg>;
template class TopicWriter<ControllerStateMsg>;
template class TopicWriter<DaemonTimingMsg>;

}  // namespace strider::dds
