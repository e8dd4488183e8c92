#pragma once
// DDS test environment: the loopback-only Cyclone config and a domain id per test process, so
// test binaries running in parallel (ctest -j) do not see each other's samples.
#include <chrono>
#include <cstddef>
#include <string>
#include <thread>
#include <vector>

#include "daemon/telemetry/dds_settings.h"
#include "daemon/telemetry/topic_reader.h"

namespace strider::dds::test {

/// Domain id for this process: 1 + pid mod 200 (0, the deployment default, is never used).
int test_domain_id();

/// Absolute path of config/dds/loopback.xml.
std::string loopback_config();

/// {test_domain_id(), loopback_config()}.
DdsSettings loopback_settings();

/// A sender / source prefix unique to this process ("t<pid>-"): a parallel test on a colliding
/// domain id cannot inject samples that a test counts.
std::string process_tag();

/// Calls done() every millisecond until it returns true (-> true) or timeout_s passes (-> false).
template <class Done>
bool poll_until(double timeout_s, Done done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

/// Takes from `reader`, `chunk` at a time, until `count` messages with keep(msg) true arrived,
/// a take failed or timeout_s passed; returns the kept messages in arrival order.
template <class Msg, class Keep>
std::vector<Msg> take_matching(TopicReader<Msg>& reader, std::size_t count, double timeout_s, Keep keep,
                               int chunk = 7) {
  std::vector<Msg> got;
  std::vector<Msg> buf(static_cast<std::size_t>(chunk));
  bool failed = false;
  poll_until(timeout_s, [&] {
    const int n = reader.take(buf.data(), chunk);
    failed = n < 0;
    for (int i = 0; i < n; ++i)
      if (keep(buf[static_cast<std::size_t>(i)])) got.push_back(buf[static_cast<std::size_t>(i)]);
    return failed || got.size() >= count;
  });
  return got;
}

}  // namespace strider::dds::test
