#include "tools/monitor/telemetry_subscription.h"

namespace strider::monitor {
namespace {

template <class Msg>
void take_all(dds::TopicReader<Msg>& reader, std::vector<Msg>& out) {
  out.clear();
  Msg buf[32];
  for (;;) {
    const int n = reader.take(buf, 32);
    for (int i = 0; i < n; ++i) out.push_back(buf[i]);
    if (n < 32) return;
  }
}

}  // namespace

TelemetrySubscription::TelemetrySubscription(const dds::DdsSettings& settings, int history_depth)
    : domain_(std::make_unique<dds::DdsDomain>(settings)),
      state_(std::make_unique<dds::StateReader>(*domain_, history_depth)),
      controller_(std::make_unique<dds::ControllerReader>(*domain_, history_depth)),
      timing_(std::make_unique<dds::TimingReader>(*domain_, history_depth)),
      faults_(std::make_unique<dds::FaultReader>(*domain_)) {}

void TelemetrySubscription::poll(TelemetrySamples& out) {
  take_all(*state_, out.state);
  take_all(*controller_, out.controller);
  take_all(*timing_, out.timing);
  take_all(*faults_, out.faults);
}

}  // namespace strider::monitor
