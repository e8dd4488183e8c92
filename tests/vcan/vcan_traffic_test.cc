// Host-side checks of the vcan loopback run (tests/vcan/hil_guest.sh inside scripts/vcan-vm,
// started by tests/vcan/hil_vcan.sh): what strider-plant and striderd did over real vcan0..2,
// judged from the files the guest exported ($STRIDER_VCAN_EXPORT), with can-utils' records as
// the independent witness of the traffic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/can/candump_log.h"
#include "drivers/can/frame_timing.h"
#include "drivers/protocol/bus_load.h"
#include "drivers/protocol/can_map.h"
#include "drivers/protocol/codecs.h"
#include "tests/support/file_text.h"
#include "tests/support/test_paths.h"

namespace strider {
namespace {

using protocol::CodecError;

const std::vector<std::string> kIfaces = {"vcan0", "vcan1", "vcan2"};  // bus b of the map on vcan<b>
constexpr double kDuration_s = 3.0;  // config/scenarios/vcan_short.yaml duration_s
constexpr double kSyncPeriod_s = 1e-3;

std::string export_dir() {
  const char* d = std::getenv("STRIDER_VCAN_EXPORT");
  return d ? d : "";
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

// The JSON token after "key": (number, true/false/null or a quoted string without quotes),
// searched from the first occurrence of `after` (to pick a nested key); "" if absent.
std::string json_token(const std::string& text, const std::string& key, const std::string& after = "") {
  std::size_t from = after.empty() ? 0 : text.find("\"" + after + "\"");
  if (from == std::string::npos) return "";
  std::size_t k = text.find("\"" + key + "\"", from);
  if (k == std::string::npos) return "";
  k = text.find(':', k) + 1;
  while (k < text.size() && text[k] == ' ') ++k;
  if (text[k] == '"') return text.substr(k + 1, text.find('"', k + 1) - k - 1);
  const std::size_t e = text.find_first_of(",}\n", k);
  return text.substr(k, e - k);
}
double json_number(const std::string& text, const std::string& key, const std::string& after = "") {
  const std::string t = json_token(text, key, after);
  return t.empty() || t == "null" ? std::nan("") : std::stod(t);
}

std::map<std::string, std::string> read_status() {
  std::map<std::string, std::string> s;
  for (const std::string& l : lines_of(export_dir() + "/status.txt"))
    if (const auto eq = l.find('='); eq != std::string::npos) s[l.substr(0, eq)] = l.substr(eq + 1);
  return s;
}

// A candump log line without its "(timestamp) " prefix: "vcan0 191##1...".
std::string without_timestamp(const std::string& line) {
  const auto p = line.find(") ");
  return p == std::string::npos ? line : line.substr(p + 2);
}

// A frame as "IFACE ID FD LEN DATA" (flags aside: the kernel adds CANFD_FDF to what cansend set).
std::string frame_key(const can::CandumpRecord& r) {
  char buf[32];
  std::string k = r.iface;
  std::snprintf(buf, sizeof buf, " %03X %d %u ", r.frame.id(), r.frame.fd ? 1 : 0, r.frame.raw.len);
  k += buf;
  for (unsigned i = 0; i < r.frame.raw.len; ++i) {
    std::snprintf(buf, sizeof buf, "%02X", r.frame.raw.data[i]);
    k += buf;
  }
  return k;
}

// cansend's "IFACE FRAME" (FRAME with '.' separators) parsed as a candump log line.
bool parse_cansend(const std::string& iface, const std::string& frame, can::CandumpRecord& out) {
  std::string f;
  for (char c : frame)
    if (c != '.') f.push_back(c);
  return can::parse_candump_line("(0.000000) " + iface + " " + f, out);
}

// The DBC's messages: id -> length (BO_ <id> <name>: <len> <sender>).
std::map<uint32_t, unsigned> dbc_messages(const std::string& path) {
  std::map<uint32_t, unsigned> out;
  for (const std::string& l : lines_of(path)) {
    if (l.rfind("BO_ ", 0) != 0) continue;
    std::istringstream s(l.substr(4));
    uint32_t id = 0;
    std::string name;
    unsigned len = 0;
    s >> id >> name >> len;
    out[id] = len;
  }
  return out;
}

// strider's decoder on one frame of bus `bus`: the codec of the frame kind its COB-ID names on
// that bus (every frame kind of frame_table.h; kWrongId when no node or leg of the map uses it).
CodecError decode_on_bus(const protocol::CanMap& map, int bus, const can::CanFrame& f) {
  const protocol::CobId cob = protocol::split_cob_id(f.id());
  if (f.is_extended() || f.is_error() || f.is_rtr()) return CodecError::kWrongFormat;
  if (f.id() == 0x000) {
    protocol::NmtMsg m;
    return protocol::decode(f, m);
  }
  if (f.id() == 0x080) {
    protocol::SyncMsg m;
    return protocol::decode(f, m);
  }
  if (cob.function == 0x200) {
    for (const protocol::LegSpec& leg : map.legs)
      if (leg.bus == bus && leg.group_id == cob.node) {
        protocol::LegCommand m;
        return protocol::decode(f, leg.group_id, m);
      }
    return CodecError::kWrongId;
  }
  if (cob.function == 0x700 && cob.node == map.controller_node_id) {
    protocol::HeartbeatMsg m;
    return protocol::decode(f, cob.node, m);
  }
  for (const protocol::NodeSpec& n : map.nodes) {
    if (n.bus != bus || n.node_id != cob.node) continue;
    switch (cob.function) {
      case 0x700: {
        protocol::HeartbeatMsg m;
        return protocol::decode(f, n.node_id, m);
      }
      case 0x080: {
        protocol::EmcyMsg m;
        return protocol::decode(f, n.node_id, m);
      }
      case 0x180:
        if (n.kind == protocol::NodeKind::kValve) {
          protocol::ValveFeedback m;
          return protocol::decode(f, n.node_id, m);
        } else if (n.kind == protocol::NodeKind::kFootMotor) {
          protocol::FootFeedback m;
          return protocol::decode(f, n.node_id, m);
        } else {
          protocol::ImuFeedback m;
          return protocol::decode(f, n.node_id, m);
        }
      default:
        return CodecError::kWrongId;
    }
  }
  return CodecError::kWrongId;
}

// The largest relative difference between two runs' ground truth (truth.csv under DIR_A and
// DIR_B of the export, the same rows and columns), and where: "row R column C" ("equal" when
// every value is; infinity, with the row counts, when the files do not line up).
double largest_truth_difference(const std::string& dir_a, const std::string& dir_b, std::string& where) {
  const auto a = lines_of(export_dir() + "/" + dir_a + "/truth.csv"), b = lines_of(export_dir() + "/" + dir_b + "/truth.csv");
  where = "equal";
  if (a.size() < 1000 || a.size() != b.size() || a[0] != b[0]) {
    where = dir_a + ": " + std::to_string(a.size()) + " rows, " + dir_b + ": " + std::to_string(b.size());
    return std::numeric_limits<double>::infinity();
  }
  double worst = 0.0;
  for (std::size_t i = 1; i < a.size(); ++i) {
    std::istringstream sa(a[i]), sb(b[i]);
    std::string ca, cb;
    for (int col = 0; std::getline(sa, ca, ',') && std::getline(sb, cb, ','); ++col) {
      const double x = std::stod(ca), d = std::abs(x - std::stod(cb)) / std::max(1.0, std::abs(x));
      if (d > worst) worst = d, where = "row " + std::to_string(i) + " column " + std::to_string(col);
    }
  }
  return worst;
}

class VcanHil : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(export_dir().empty()) << "STRIDER_VCAN_EXPORT is not set (run through tests/vcan/hil_vcan.sh)";
    map_ = protocol::load_can_map(test::source_path("config/can/can_map.yaml"));
    ASSERT_EQ(map_.buses.size(), kIfaces.size());
  }
  protocol::CanMap map_;
};

// The lockstep HIL run over vcan0..2 (lockstep/: recorded, frames injected) against
// the same scenario in lockstep on the userspace virtual bus (host_virtual/, run by
// hil_vcan.sh): the thresholds of the virtual-bus HIL tests (test_hil.cc: no fall, height
// 0.75 +- 0.02 m above 0.73 m, roll within 0.05 rad) and, since lockstep HIL is
// deterministic and the transport must not matter, the same metrics and the same ground truth.
// The ground truth agrees to 1e-4 relative (measured: 5e-8 relative at most, the CSV's 9 digits;
// the same binaries, but glibc's libm picks other code paths on the host's CPU than on qemu's).
// The injected frames must not change it (InjectedFramesAreCountedAndControlIsKept), nor may the
// kernel's delivery order: the vcan loopback delivered a leg command after the next SYNC in
// about one run in four (per-CPU receive backlogs, docs/vcan.md), the plant then stepped on the
// command before and the run left the virtual-bus run; the plant now waits for it (plant.log
// counts them).
TEST_F(VcanHil, LockstepRunMatchesTheVirtualBusRun) {
  const auto st = read_status();
  ASSERT_EQ(st.count("lockstep_rc"), 1u) << "the guest script did not finish the lockstep run";
  EXPECT_EQ(st.at("lockstep_rc"), "0") << test::read_text(export_dir() + "/lockstep.log");
  const std::string r = test::read_text(export_dir() + "/lockstep/report.json");
  const std::string v = test::read_text(export_dir() + "/host_virtual/report.json");
  ASSERT_FALSE(r.empty()) << "no lockstep/report.json";
  ASSERT_FALSE(v.empty()) << "no host_virtual/report.json (the virtual-bus reference run)";
  EXPECT_EQ(json_token(r, "error"), "");
  EXPECT_EQ(json_token(r, "transport"), "socketcan:vcan0,socketcan:vcan1,socketcan:vcan2");
  EXPECT_EQ(json_token(v, "transport").rfind("virtual:", 0), 0u);
  EXPECT_EQ(json_token(r, "clock"), "lockstep");
  EXPECT_EQ(json_token(r, "completed"), "true");
  EXPECT_EQ(json_token(r, "fell"), "false") << "fell at " << json_token(r, "fall_time_s");
  EXPECT_NEAR(json_number(r, "height_mean_m"), 0.75, 0.02);
  EXPECT_GT(json_number(r, "height_min_m"), 0.73);
  EXPECT_LE(json_number(r, "roll_abs_max_rad"), 0.05);
  for (const char* k : {"vx_mean_last2s_mps", "vx_rms_error_mps", "max_tracked_speed_mps", "height_mean_m",
                        "height_min_m", "roll_abs_max_rad", "pitch_abs_max_rad", "lateral_drift_m"}) {
    EXPECT_NEAR(json_number(r, k), json_number(v, k), 1e-4) << k;
    std::printf("%-22s vcan %-14s virtual bus %s\n", k, json_token(r, k).c_str(), json_token(v, k).c_str());
  }
  std::string where;
  const double worst = largest_truth_difference("lockstep", "host_virtual", where);
  EXPECT_LE(worst, 1e-4) << "ground truth differs from the virtual-bus run by " << worst << " (relative) at " << where;
  std::printf("ground truth vs the virtual-bus run: largest relative difference %.3g (%s)\n", worst, where.c_str());
  std::printf("lockstep run in the VM: %s s wall (guest clock), report wall_s %s\n",
              st.count("lockstep_wall_s") ? st.at("lockstep_wall_s").c_str() : "?", json_token(r, "wall_s").c_str());
  const std::string plant_log = test::read_text(export_dir() + "/lockstep/plant.log");
  const std::size_t late = plant_log.find("leg commands after the next SYNC");
  EXPECT_NE(late, std::string::npos) << "plant.log has no late-command count";
  if (late != std::string::npos) std::printf("plant: %s\n", plant_log.substr(late, plant_log.find('\n', late) - late).c_str());
}

// candump -L recorded the lockstep traffic; strider's codecs decode every frame, each frame's id
// and length is a message of config/can/strider.dbc, and the only frames that do not decode are
// exactly the ones canplayer injected. Every bus carried a SYNC per simulated millisecond.
TEST_F(VcanHil, EveryRecordedFrameDecodesWithTheDbc) {
  const auto dbc = dbc_messages(test::source_path("config/can/strider.dbc"));
  ASSERT_GT(dbc.size(), 20u);
  std::multiset<std::string> injected;
  for (const std::string& l : lines_of(export_dir() + "/injected.txt")) {
    std::istringstream s(l);
    std::string kind, iface, frame;
    s >> kind >> iface >> frame;
    can::CandumpRecord rec;
    ASSERT_TRUE(parse_cansend(iface, frame, rec)) << "injected.txt: " << l;
    injected.insert(frame_key(rec));
  }
  EXPECT_EQ(injected.size(), 12u) << "the injector sent " << injected.size() << " of 12 frames";
  const auto log = lines_of(export_dir() + "/candump.log");
  ASSERT_GT(log.size(), 30000u) << "candump recorded " << log.size() << " frames";
  std::multiset<std::string> undecoded;
  std::map<std::string, long> syncs, by_error;
  for (const std::string& line : log) {
    can::CandumpRecord rec;
    std::string why;
    ASSERT_TRUE(can::parse_candump_line(line, rec, &why)) << "candump.log: '" << line << "': " << why;
    int bus = -1;
    for (std::size_t b = 0; b < kIfaces.size(); ++b)
      if (rec.iface == kIfaces[b]) bus = static_cast<int>(b);
    ASSERT_GE(bus, 0) << "frame on an interface of no bus: " << line;
    const CodecError e = decode_on_bus(map_, bus, rec.frame);
    if (e != CodecError::kOk) {
      undecoded.insert(frame_key(rec));
      ++by_error[protocol::to_string(e)];
      continue;
    }
    const auto d = dbc.find(rec.frame.id());
    ASSERT_NE(d, dbc.end()) << "decoded but not in the DBC: " << line;
    EXPECT_EQ(d->second, rec.frame.raw.len) << "DBC length differs: " << line;
    if (rec.frame.id() == 0x080) ++syncs[rec.iface];
  }
  EXPECT_TRUE(undecoded == injected) << undecoded.size() << " frames did not decode, " << injected.size()
                                     << " were injected; first undecoded: "
                                     << (undecoded.empty() ? "-" : *undecoded.begin());
  for (const auto& [err, n] : by_error) std::printf("not decoded (%s): %ld\n", err.c_str(), n);
  for (const std::string& i : kIfaces) {
    // The plant stops at duration_s; the daemon may send a SYNC or two more before SIGTERM.
    EXPECT_GE(syncs[i], std::lround(kDuration_s / kSyncPeriod_s) - 2) << i;
    EXPECT_LE(syncs[i], std::lround(kDuration_s / kSyncPeriod_s) + 50) << i;
    std::printf("%s: %ld SYNC frames\n", i.c_str(), syncs[i]);
  }
  std::printf("candump -L: %zu frames\n", log.size());
}

// strider-candump (strider's SocketCAN backend and log formatter) and can-utils' candump -L saw
// the same traffic. Both read the kernel's receive timestamp of the same skb, so the lines agree
// including the timestamps once each record is ordered by it (ties by text). The order as read
// can differ between two sockets on a 2-vCPU guest (frames sent on both CPUs at once reach each
// socket in either order): that count is printed, not asserted.
TEST_F(VcanHil, StriderCandumpAgreesWithCandump) {
  std::map<std::string, std::vector<std::string>> from_candump;
  for (const std::string& l : lines_of(export_dir() + "/candump.log")) {
    const std::string t = without_timestamp(l);
    from_candump[t.substr(0, t.find(' '))].push_back(l);
  }
  for (const std::string& i : kIfaces) {
    std::vector<std::string> ours = lines_of(export_dir() + "/strider-candump-" + i + ".log");
    std::vector<std::string> theirs = from_candump[i];
    ASSERT_GT(theirs.size(), 1000u) << i;
    std::size_t reordered = 0;
    for (std::size_t k = 0; k < std::min(ours.size(), theirs.size()); ++k) reordered += ours[k] != theirs[k];
    std::sort(ours.begin(), ours.end());  // "(seconds.micros) ..." with a fixed-width time: by time, then text
    std::sort(theirs.begin(), theirs.end());
    std::size_t k = 0;
    while (k < ours.size() && k < theirs.size() && ours[k] == theirs[k]) ++k;
    EXPECT_EQ(ours.size(), theirs.size()) << i << ": strider-candump " << ours.size() << " lines, candump " << theirs.size();
    EXPECT_EQ(k, std::max(ours.size(), theirs.size()))
        << i << ": first difference at line " << k + 1 << ": strider-candump '" << (k < ours.size() ? ours[k] : "")
        << "' vs candump '" << (k < theirs.size() ? theirs[k] : "") << "'";
    std::printf("%s: %zu lines each, %zu equal in time order; %zu positions differ in the order read\n", i.c_str(),
                theirs.size(), k, reordered);
  }
}

// The frames canplayer injected into the recorded lockstep run (6 with ids no node of the map
// uses, 6 node feedback ids with the wrong format or length) were counted by the daemon, which
// kept control: the walk thresholds (above) hold, no fall, and it never entered damping.
// "IFACE ID#DATA" / "IFACE ID##DATA" without the CAN FD flags nibble after "##" (the kernel
// adds CANFD_FDF to what cansend was given: 1 -> 5).
std::string without_fd_flags(std::string frame) {
  if (const auto k = frame.find("##"); k != std::string::npos && k + 2 < frame.size()) frame.erase(k + 2, 1);
  return frame;
}

// Frames candump recorded after the run's last SYNC on their interface may come after the
// daemon stopped reading: those need not be counted (at most every injected one is).
TEST_F(VcanHil, InjectedFramesAreCountedAndControlIsKept) {
  long unknown = 0, malformed = 0;
  std::map<std::string, std::string> kind_of;  // "IFACE FRAME" as candump -L prints it -> kind
  for (const std::string& l : lines_of(export_dir() + "/injected.txt")) {
    std::istringstream in(l);
    std::string kind, iface, frame;
    in >> kind >> iface >> frame;
    (kind == "unknown" ? unknown : malformed) += 1;
    frame.erase(std::remove(frame.begin(), frame.end(), '.'), frame.end());  // cansend's optional dots
    kind_of[without_fd_flags(iface + " " + frame)] = kind;
  }
  ASSERT_EQ(unknown, 6);
  ASSERT_EQ(malformed, 6);
  std::map<std::string, std::string> last_sync;  // iface -> "(s.us)" of its last SYNC
  std::vector<std::pair<std::string, std::string>> injected_seen;  // (time, "IFACE FRAME")
  for (const std::string& l : lines_of(export_dir() + "/candump.log")) {
    const std::string time = l.substr(0, l.find(' ')), rest = without_fd_flags(without_timestamp(l));
    if (rest.find(" 080#") != std::string::npos) last_sync[rest.substr(0, rest.find(' '))] = time;
    if (kind_of.count(rest)) injected_seen.emplace_back(time, rest);
  }
  long unknown_in_run = 0, malformed_in_run = 0;
  for (const auto& [time, key] : injected_seen)  // fixed-width "(s.us)": text order is time order
    if (time <= last_sync[key.substr(0, key.find(' '))]) (kind_of[key] == "unknown" ? unknown_in_run : malformed_in_run) += 1;
  std::printf("injected before the last SYNC of their bus: %ld unknown, %ld malformed (of 6 each)\n", unknown_in_run,
              malformed_in_run);
  ASSERT_GE(unknown_in_run, 3) << "the injector sent too late to test the daemon's counting";
  ASSERT_GE(malformed_in_run, 3) << "the injector sent too late to test the daemon's counting";
  const std::string t = test::read_text(export_dir() + "/lockstep/daemon/timing.json");
  ASSERT_FALSE(t.empty()) << "no lockstep/daemon/timing.json";
  EXPECT_GE(json_number(t, "unknown_frames"), unknown_in_run);
  EXPECT_LE(json_number(t, "unknown_frames"), unknown);
  EXPECT_GE(json_number(t, "rejected_frames"), malformed_in_run);
  EXPECT_LE(json_number(t, "rejected_frames"), malformed);
  const std::string faults = test::read_text(export_dir() + "/lockstep/daemon/faults.log");
  EXPECT_EQ(faults.find("-> damp"), std::string::npos) << faults;
  const std::string r = test::read_text(export_dir() + "/lockstep/report.json");
  EXPECT_EQ(json_token(r, "fell"), "false");
  EXPECT_NEAR(json_number(r, "height_mean_m"), 0.75, 0.02);
  EXPECT_GT(json_number(r, "height_min_m"), 0.73);
  EXPECT_LE(json_number(r, "roll_abs_max_rad"), 0.05);
  // The run's ground truth is the virtual-bus run's: LockstepRunMatchesTheVirtualBusRun.
  std::printf("daemon counted unknown_frames %s, rejected_frames %s\n", json_token(t, "unknown_frames").c_str(),
              json_token(t, "rejected_frames").c_str());
}

// vcan has no bit rate, so the bus load comes from the recorded frames: each frame's worst-case
// duration (can::frame_bits, bit stuffing included, at the map's 1 / 5 Mbit/s) summed over the
// simulated time between the first and the last SYNC of the bus. It must agree with the
// protocol's budget (compute_bus_load, docs/can-protocol.md: 54.8 / 54.8 / 16.2 %) within 10 %;
// the budget also counts EMCY and NMT at their inhibit-time bound, which a healthy run does not
// send, so the recorded load is a little lower.
TEST_F(VcanHil, RecordedBusLoadMatchesTheProtocolBudget) {
  const std::vector<protocol::BusLoad> budget = protocol::compute_bus_load(map_);
  std::vector<double> busy_ns(kIfaces.size(), 0.0);
  std::vector<long> syncs(kIfaces.size(), 0);
  for (const std::string& line : lines_of(export_dir() + "/candump.log")) {
    can::CandumpRecord rec;
    if (!can::parse_candump_line(line, rec)) continue;  // EveryRecordedFrameDecodesWithTheDbc reports it
    for (std::size_t b = 0; b < kIfaces.size(); ++b) {
      if (rec.iface != kIfaces[b]) continue;
      if (rec.frame.id() == 0x080) ++syncs[b];
      if (syncs[b] == 0) continue;  // from the first SYNC on
      const bool brs = (rec.frame.raw.flags & CANFD_BRS) != 0;
      busy_ns[b] += static_cast<double>(can::frame_time_ns(can::frame_bits(rec.frame.fd, brs, rec.frame.raw.len),
                                                           map_.buses[b].bitrate, map_.buses[b].dbitrate));
    }
  }
  for (std::size_t b = 0; b < kIfaces.size(); ++b) {
    ASSERT_GT(syncs[b], 1000) << kIfaces[b];
    const double load = busy_ns[b] / (static_cast<double>(syncs[b]) * kSyncPeriod_s * 1e9);
    EXPECT_NEAR(load / budget[b].total, 1.0, 0.10) << kIfaces[b] << " (" << map_.buses[b].name << "): recorded "
                                                    << 100 * load << " %, budget " << 100 * budget[b].total << " %";
    std::printf("%s (%s): recorded load %.2f %%, protocol budget %.2f %%, ratio %.3f\n", kIfaces[b].c_str(),
                map_.buses[b].name.c_str(), 100 * load, 100 * budget[b].total, load / budget[b].total);
  }
}

// The real-time run of the same scenario inside the VM: it completes, writes its report with the
// daemon's timing table and transport, and the daemon's fault log exists. Whether the 1 kHz servo
// holds its deadlines under qemu TCG is measured and printed, not asserted (docs/vcan.md).
TEST_F(VcanHil, RealtimeRunCompletesWithItsTimingTable) {
  const auto st = read_status();
  ASSERT_EQ(st.count("realtime_rc"), 1u) << "the guest script did not finish the real-time run";
  EXPECT_EQ(st.at("realtime_rc"), "0") << test::read_text(export_dir() + "/realtime.log");
  const std::string r = test::read_text(export_dir() + "/realtime/report.json");
  ASSERT_FALSE(r.empty()) << "no realtime/report.json";
  EXPECT_EQ(json_token(r, "error"), "");
  EXPECT_EQ(json_token(r, "completed"), "true");
  EXPECT_EQ(json_token(r, "clock"), "realtime");
  EXPECT_EQ(json_token(r, "transport"), "socketcan:vcan0,socketcan:vcan1,socketcan:vcan2");
  // THOC and MPC run only once the supervisor has every node; under TCG it may never get there.
  EXPECT_GT(json_number(r, "count", "servo_latency_us"), 0) << "no servo timing in the report";
  for (const char* h : {"servo_latency_us", "servo_compute_us", "thoc_compute_us", "mpc_compute_us"}) {
    EXPECT_FALSE(json_token(r, "count", h).empty()) << h << " missing from the timing table";
    std::printf("real time %s: p50 %s p99 %s max %s (count %s)\n", h, json_token(r, "p50", h).c_str(),
                json_token(r, "p99", h).c_str(), json_token(r, "max", h).c_str(), json_token(r, "count", h).c_str());
  }
  // Faults are reported: the supervisor's state lines at least ("init -> wait_nodes").
  EXPECT_NE(test::read_text(export_dir() + "/realtime/daemon/faults.log").find("init -> "), std::string::npos);
  std::printf("real time: fell %s, vx_mean_last2s %s m/s, overruns servo %s, incomplete bus cycles %s, "
              "rejected frames %s\n",
              json_token(r, "fell").c_str(), json_token(r, "vx_mean_last2s_mps").c_str(),
              json_token(r, "servo", "overruns").c_str(), json_token(r, "incomplete_cycles").c_str(),
              json_token(r, "rejected_frames").c_str());
  std::printf("real time fault log:\n%s", test::read_text(export_dir() + "/realtime/daemon/faults.log").substr(0, 3000).c_str());
  std::printf("canbusload during the real-time run:\n%s", test::read_text(export_dir() + "/canbusload.txt").substr(0, 4000).c_str());
}

}  // namespace
}  // namespace strider
