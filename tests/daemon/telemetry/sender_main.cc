// dds_test_sender: the other process of the cross-process DDS tests (tests only).
//
//   dds_test_sender commands DOMAIN CONFIG SENDER COUNT
//     waits (10 s) for one command reader, writes COUNT commands (test_patterns.h), waits
//     (10 s) for their acknowledgements, exits 0.
//   dds_test_sender faults DOMAIN CONFIG SOURCE COUNT
//     writes COUNT fault events at once (no reader yet), prints "written", then waits (10 s
//     each) for a reader, its acknowledgements and for the reader to go away again, exits 0.
//     The writer must outlive the acknowledgements: Cyclone 0.10 acknowledges a late joiner's
//     history on receipt but delivers it only once the reader is in sync with the writer, and
//     drops what it holds if the writer disappears first.
//   dds_test_sender walk DOMAIN CONFIG SENDER SECONDS
//     waits (SECONDS) for one command reader, then writes "walk at 0.3 m/s" commands at 50 Hz
//     for SECONDS, exits 0 (the DDS Security test's operator, monitor, intruder, anyone).
//   dds_test_sender flood DOMAIN CONFIG SENDER SECONDS
//     waits (10 s) for one command reader, then writes commands at 10 kHz (absolute 100 us
//     steps; when more than 1 ms behind it goes on from now instead of bursting) for SECONDS:
//     every 10th one invalid (vx 10 m/s, past command.max_vx_mps), the others a valid damp.
//     Prints "flood: VALID valid, INVALID invalid in S s (R Hz)", waits (10 s) for the acks.
// Exit codes: 1 bad arguments or set-up error (e.g. a topic security does not allow), 2 no
// reader matched, 3 write failed, 4 no acks, 5 the reader did not go away.
#include <time.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>

#include "daemon/telemetry/bounded_string.h"
#include "daemon/telemetry/dds_domain.h"
#include "daemon/telemetry/topics.h"
#include "tests/daemon/telemetry/test_patterns.h"

namespace {

constexpr double kWaitS = 10.0;  // generous: discovery on loopback takes well under 1 s

int send_commands(const strider::dds::DdsDomain& domain, const std::string& sender, int count) {
  strider::dds::CommandWriter writer(domain);
  if (!writer.wait_for_readers(1, kWaitS)) return 2;
  for (int i = 0; i < count; ++i)
    if (!writer.write(strider::dds::test::command_pattern(sender, i))) return 3;
  return writer.wait_for_acks(kWaitS) ? 0 : 4;
}

int send_faults(const strider::dds::DdsDomain& domain, const std::string& source, int count) {
  strider::dds::FaultWriter writer(domain);
  for (int i = 0; i < count; ++i)
    if (!writer.write(strider::dds::test::fault_pattern(source, i))) return 3;
  std::printf("written\n");
  std::fflush(stdout);
  if (!writer.wait_for_readers(1, kWaitS)) return 2;
  if (!writer.wait_for_acks(kWaitS)) return 4;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kWaitS);
  while (writer.matched_readers() != 0) {
    if (std::chrono::steady_clock::now() > deadline) return 5;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return 0;
}

int send_walk(const strider::dds::DdsDomain& domain, const std::string& sender, double seconds) {
  strider::dds::CommandWriter writer(domain);
  if (!writer.wait_for_readers(1, seconds)) return 2;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (std::uint32_t seq = 0; std::chrono::steady_clock::now() < end; ++seq) {
    strider::dds::OperatorCommandMsg c;
    c.seq = seq;
    strider::dds::copy_bounded(c.sender_id, sender);
    c.vx_mps = 0.3;
    c.mode = strider::dds::CommandMode::kWalk;
    if (!writer.write(c)) return 3;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}

int send_flood(const strider::dds::DdsDomain& domain, const std::string& sender, double seconds) {
  strider::dds::CommandWriter writer(domain);
  if (!writer.wait_for_readers(1, kWaitS)) return 2;
  constexpr std::int64_t kStepNs = 100'000;  // 10 kHz
  const auto now_ns = [] {
    timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  };
  const std::int64_t start = now_ns(), end = start + static_cast<std::int64_t>(seconds * 1e9);
  std::int64_t next = start;
  long valid = 0, invalid = 0;
  for (std::uint32_t seq = 0; now_ns() < end; ++seq) {
    strider::dds::OperatorCommandMsg c;
    c.seq = seq;
    strider::dds::copy_bounded(c.sender_id, sender);
    c.mode = strider::dds::CommandMode::kDamp;
    c.vx_mps = seq % 10 == 9 ? 10.0 : 0.0;
    if (!writer.write(c)) return 3;
    ++(seq % 10 == 9 ? invalid : valid);
    next += kStepNs;
    const std::int64_t t = now_ns();
    if (t > next + 1'000'000) next = t;
    const timespec ts{static_cast<time_t>(next / 1'000'000'000), static_cast<long>(next % 1'000'000'000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
  const double s = 1e-9 * static_cast<double>(now_ns() - start);
  std::printf("flood: %ld valid, %ld invalid in %.3f s (%.0f Hz)\n", valid, invalid, s, (valid + invalid) / s);
  std::fflush(stdout);
  return writer.wait_for_acks(kWaitS) ? 0 : 4;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s commands|faults|walk|flood DOMAIN CONFIG SENDER COUNT|SECONDS\n", argv[0]);
    return 1;
  }
  const std::string what = argv[1];
  try {
    const strider::dds::DdsDomain domain(strider::dds::DdsSettings{std::atoi(argv[2]), argv[3]});
    if (what == "commands") return send_commands(domain, argv[4], std::atoi(argv[5]));
    if (what == "faults") return send_faults(domain, argv[4], std::atoi(argv[5]));
    if (what == "walk") return send_walk(domain, argv[4], std::atof(argv[5]));
    if (what == "flood") return send_flood(domain, argv[4], std::atof(argv[5]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_test_sender: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "dds_test_sender: unknown mode '%s'\n", what.c_str());
  return 1;
}
