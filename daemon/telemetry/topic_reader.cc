#include "daemon/telemetry/topic_reader.h"

#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/detail/topic_traits.h"

namespace strider::dds {

namespace {

template <class Msg>
detail::TopicQos reader_qos(int history_depth) {
  detail::TopicQos q = detail::TopicTraits<Msg>::kQos;
  if (history_depth > 0 && q.keep_last > 0) q.keep_last = history_depth;
  return q;
}

}  // namespace

template <class Msg>
TopicReader<Msg>::TopicReader(const DdsDomain& domain, int history_depth)
    : endpoint_(domain.participant(), detail::TopicTraits<Msg>::type(), detail::TopicTraits<Msg>::kName,
                reader_qos<Msg>(history_depth), detail::TopicTraits<Msg>::kTakeBatch) {}

template <class Msg>
int TopicReader<Msg>::take(Msg* out, int max) {
  using CType = typename detail::TopicTraits<Msg>::CType;
  int stored = 0;
  while (stored < max) {
    const int want = (max - stored) < endpoint_.batch() ? (max - stored) : endpoint_.batch();
    const int got = endpoint_.take_batch(want);
    if (got < 0) return stored > 0 ? stored : -1;
    for (int i = 0; i < got; ++i) {
      if (!endpoint_.valid(i)) continue;  // instance-state change, no data
      if (detail::from_c(*static_cast<const CType*>(endpoint_.sample(i)), out[stored]))
        ++stored;
      else
        ++rejected_;
    }
    if (got < want) break;  // reader drained
  }
  return stored;
}

template <class Msg>
bool TopicReader<Msg>::wait_for_writers(int n, double timeout_s) {
  return endpoint_.wait_for_writers(n, timeout_s);
}

template <class Msg>
bool TopicReader<Msg>::wait_for_data(double timeout_s) {
  return endpoint_.wait_for_data(timeout_s);
}

template <class Msg>
int TopicReader<Msg>::matched_writers() const {
  return endpoint_.matched_writers();
}

template class TopicReader<OperatorCommandMsg>;
template class TopicReader<FaultEventMsg>;
template class TopicReader<RobotStateMsg>;
template class TopicReader<ControllerStateMsg>;
template class TopicReader<DaemonTimingMsg>;

}  // namespace strider::dds
