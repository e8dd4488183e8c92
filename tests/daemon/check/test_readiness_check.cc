// striderd --check's probes (daemon/check): each verdict on fake /proc, /sys and /boot trees
// (the RT group scheduling trap, CPU isolation, the kernel model), the CAN interface verdicts,
// the report's pass / fail logic and JSON, and one short real latency measurement.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "daemon/check/can_interface_probe.h"
#include "daemon/check/host_probes.h"
#include "daemon/check/wakeup_latency.h"

namespace strider::daemon::check {
namespace {

namespace fs = std::filesystem;

// A fake root with the files a test writes below it.
class FakeRoot {
 public:
  FakeRoot() : dir_(fs::temp_directory_path() / ("strider_check_" + std::to_string(getpid()) + "_" +
                                                  ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~FakeRoot() { fs::remove_all(dir_); }
  void write(const std::string& rel, const std::string& text) const {
    fs::create_directories((dir_ / rel).parent_path());
    std::ofstream(dir_ / rel) << text;
  }
  std::string path() const { return dir_.string(); }

 private:
  fs::path dir_;
};

TEST(CpuList, ParsesKernelCpuLists) {
  EXPECT_EQ(parse_cpu_list("0-2,5\n"), (std::vector<int>{0, 1, 2, 5}));
  EXPECT_EQ(parse_cpu_list("3"), (std::vector<int>{3}));
  EXPECT_TRUE(parse_cpu_list("\n").empty());
  EXPECT_THROW(parse_cpu_list("1-x"), std::invalid_argument);
}

TEST(Kernel, PreemptRtPassesAndOtherModelsFailNamingTheModel) {
  FakeRoot r;
  EXPECT_EQ(probe_kernel(r.path(), "#1 SMP PREEMPT_RT Debian 6.1.0-rt").status, Status::kPass);
  r.write("sys/kernel/realtime", "1\n");
  EXPECT_EQ(probe_kernel(r.path(), "#1 SMP").status, Status::kPass);  // the sysfs flag alone is enough
  FakeRoot plain;
  const CheckItem dyn = probe_kernel(plain.path(), "#1 SMP PREEMPT_DYNAMIC Debian");
  EXPECT_EQ(dyn.status, Status::kFail);
  EXPECT_TRUE(dyn.required);
  EXPECT_NE(dyn.reason.find("PREEMPT_DYNAMIC"), std::string::npos) << dyn.reason;
  EXPECT_NE(dyn.reason.find("linux-image-rt"), std::string::npos) << dyn.reason;
  EXPECT_NE(probe_kernel(plain.path(), "#1 SMP").reason.find("model none"), std::string::npos);
}

// The trap: a v1 cpu cgroup with cpu.rt_runtime_us = 0 (a fresh systemd service cgroup on a
// CONFIG_RT_GROUP_SCHED kernel) -> fail naming the file, whatever SCHED_FIFO gave.
TEST(RtGroupSched, ZeroBudgetCgroupIsTheTrap) {
  FakeRoot r;
  r.write("proc/sys/kernel/sched_rt_runtime_us", "950000\n");
  r.write("proc/sys/kernel/sched_rt_period_us", "1000000\n");
  r.write("proc/self/cgroup", "4:memory:/x\n2:cpu,cpuacct:/system.slice/striderd.service\n0::/\n");
  r.write("sys/fs/cgroup/cpu,cpuacct/system.slice/striderd.service/cpu.rt_runtime_us", "0\n");
  r.write("boot/config-6.1.0", "CONFIG_RT_GROUP_SCHED=y\n");
  const CheckItem it = probe_rt_group_sched(r.path(), "6.1.0", FifoTrial{90, 0});
  EXPECT_EQ(it.status, Status::kFail);
  EXPECT_NE(it.reason.find("system.slice/striderd.service/cpu.rt_runtime_us = 0"), std::string::npos) << it.reason;
  EXPECT_NE(it.detail.find("\"config_rt_group_sched\": \"y\""), std::string::npos) << it.detail;

  // The same cgroup with a budget passes; so does a kernel without per-cgroup budgets.
  r.write("sys/fs/cgroup/cpu,cpuacct/system.slice/striderd.service/cpu.rt_runtime_us", "950000\n");
  EXPECT_EQ(probe_rt_group_sched(r.path(), "6.1.0", FifoTrial{90, 0}).status, Status::kPass);
  FakeRoot flat;
  flat.write("proc/sys/kernel/sched_rt_runtime_us", "-1\n");
  flat.write("proc/self/cgroup", "0::/system.slice/striderd.service\n");
  const CheckItem ok = probe_rt_group_sched(flat.path(), "6.1.0", FifoTrial{90, 0});
  EXPECT_EQ(ok.status, Status::kPass) << ok.reason;
  EXPECT_NE(ok.reason.find("no throttling"), std::string::npos) << ok.reason;
  // No CPU time at all for real-time threads.
  flat.write("proc/sys/kernel/sched_rt_runtime_us", "0\n");
  EXPECT_EQ(probe_rt_group_sched(flat.path(), "6.1.0", FifoTrial{90, 0}).status, Status::kFail);
}

TEST(RtGroupSched, EpermAsRootIsReportedAsTheTrap) {
  if (geteuid() != 0) GTEST_SKIP() << "the EPERM-as-root verdict needs euid 0";
  FakeRoot r;
  r.write("proc/sys/kernel/sched_rt_runtime_us", "950000\n");
  r.write("proc/self/cgroup", "0::/\n");
  const CheckItem it = probe_rt_group_sched(r.path(), "x", FifoTrial{90, EPERM});
  EXPECT_EQ(it.status, Status::kFail);
  EXPECT_NE(it.reason.find("EPERM"), std::string::npos) << it.reason;
}

TEST(CpuIsolation, UnpinnedWarnsIsolatedPassesForbiddenFails) {
  FakeRoot r;
  r.write("sys/devices/system/cpu/isolated", "2-3\n");
  r.write("sys/devices/system/cpu/nohz_full", "2-3\n");
  const std::vector<int> all{0, 1, 2, 3};
  const CheckItem unpinned = probe_cpu_isolation(r.path(), {-1, -1, -1}, all);
  EXPECT_EQ(unpinned.status, Status::kWarn);
  EXPECT_FALSE(unpinned.required);
  EXPECT_EQ(probe_cpu_isolation(r.path(), {2, 3, 3}, all).status, Status::kPass);
  const CheckItem shared = probe_cpu_isolation(r.path(), {1, 3, 3}, all);
  EXPECT_EQ(shared.status, Status::kWarn);
  EXPECT_NE(shared.reason.find("servo 1"), std::string::npos) << shared.reason;
  const CheckItem forbidden = probe_cpu_isolation(r.path(), {2, 3, 3}, {0, 1});
  EXPECT_EQ(forbidden.status, Status::kFail);
  EXPECT_TRUE(forbidden.required);
}

TEST(CanBus, VerdictsForVirtualVcanAndRealControllers) {
  EXPECT_EQ(judge_can_bus("left_leg", "virtual:strider-left_leg?bitrate=1000000", 1000000, 5000000, {}).status,
            Status::kPass);
  const CheckItem absent = judge_can_bus("left_leg", "socketcan:can0", 1000000, 5000000, {});
  EXPECT_EQ(absent.status, Status::kFail);
  EXPECT_NE(absent.reason.find("strider-can@can0"), std::string::npos) << absent.reason;

  CanLinkInfo l;
  l.present = true;
  l.arp_type = 280;
  l.up = true;
  l.mtu = 72;
  l.kind = "can";
  l.bitrate = 1000000;
  l.dbitrate = 5000000;
  l.can_state = "error-active";
  EXPECT_EQ(judge_can_bus("b", "socketcan:can0", 1000000, 5000000, l).status, Status::kPass);
  CanLinkInfo slow = l;
  slow.dbitrate = 2000000;
  const CheckItem wrong = judge_can_bus("b", "socketcan:can0", 1000000, 5000000, slow);
  EXPECT_EQ(wrong.status, Status::kFail);
  EXPECT_NE(wrong.reason.find("2000 kbit/s"), std::string::npos) << wrong.reason;
  CanLinkInfo off = l;
  off.can_state = "bus-off";
  EXPECT_EQ(judge_can_bus("b", "socketcan:can0", 1000000, 5000000, off).status, Status::kFail);
  CanLinkInfo classic = l;
  classic.mtu = 16;
  EXPECT_EQ(judge_can_bus("b", "socketcan:can0", 1000000, 5000000, classic).status, Status::kFail);
  CanLinkInfo down = l;
  down.up = false;
  EXPECT_EQ(judge_can_bus("b", "socketcan:can0", 1000000, 5000000, down).status, Status::kFail);
  CanLinkInfo vcan = l;
  vcan.kind = "vcan";
  vcan.bitrate = vcan.dbitrate = 0;
  EXPECT_EQ(judge_can_bus("b", "socketcan:vcan0", 1000000, 5000000, vcan).status, Status::kPass);
}

// This host's loopback interface through sysfs and rtnetlink: present, not CAN.
TEST(CanBus, ReadsARealLinkFromTheKernel) {
  const CanLinkInfo lo = read_can_link("lo");
  ASSERT_TRUE(lo.present);
  EXPECT_EQ(lo.arp_type, 772);  // ARPHRD_LOOPBACK
  EXPECT_TRUE(lo.up);
  EXPECT_GT(lo.mtu, 0);
  EXPECT_FALSE(read_can_link("strider-no-such-if").present);
  EXPECT_EQ(judge_can_bus("b", "socketcan:lo", 1000000, 5000000, lo).status, Status::kFail);
}

// A kernel vcan (ctest vcan_readiness_check: scripts/vcan-vm makes vcan0 in a qemu VM with
// Debian's kernel; this host's kernel has no CAN): sysfs and rtnetlink say vcan, CAN type,
// up, the VM's MTU, no bit timing; the verdict passes for FD (72) and fails for classic (16).
TEST(CanBus, KernelVcanReadsAsVcan) {
  const char* iface = std::getenv("STRIDER_CHECK_VCAN_IFACE");
  if (!iface) GTEST_SKIP() << "runs in the vcan VM (ctest -L vcan: vcan_readiness_check)";
  const int mtu = std::atoi(std::getenv("STRIDER_CHECK_VCAN_MTU") ? std::getenv("STRIDER_CHECK_VCAN_MTU") : "72");
  const CanLinkInfo l = read_can_link(iface);
  ASSERT_TRUE(l.present);
  EXPECT_EQ(l.arp_type, 280);  // ARPHRD_CAN
  EXPECT_TRUE(l.up);
  EXPECT_EQ(l.mtu, mtu);
  EXPECT_EQ(l.kind, "vcan");
  EXPECT_EQ(l.bitrate, 0u);
  const CheckItem it = judge_can_bus("left_leg", std::string("socketcan:") + iface, 1000000, 5000000, l);
  EXPECT_EQ(it.status, mtu == 72 ? Status::kPass : Status::kFail) << it.reason;
  EXPECT_NE(it.detail.find("\"kind\": \"vcan\""), std::string::npos) << it.detail;
}

TEST(Report, RequiredFailuresFailTheCheckAndJsonCarriesEveryItem) {
  CheckReport r;
  r.config = "/etc/strider/striderd.yaml";
  r.items.push_back({"kernel", Status::kPass, true, "PREEMPT_RT", "\"model\": \"PREEMPT_RT\""});
  r.items.push_back({"cpu_isolation", Status::kWarn, false, "not pinned", ""});
  EXPECT_TRUE(r.ok());
  r.items.push_back({"latency", Status::kFail, true, "max \"900\" us", ""});
  EXPECT_FALSE(r.ok());
  const std::string j = format_json(r);
  EXPECT_NE(j.find("\"ok\": false"), std::string::npos) << j;
  EXPECT_NE(j.find("\"reason\": \"max \\\"900\\\" us\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"model\": \"PREEMPT_RT\""), std::string::npos) << j;
  const std::string t = format_text(r);
  EXPECT_NE(t.find("NOT READY (failed: latency"), std::string::npos) << t;
  EXPECT_NE(t.find("WARN  cpu_isolation"), std::string::npos) << t;
}

// A real 0.2 s measurement at normal priority: one sample per period, the verdict against
// the limit (counts, not timing: the machine is shared).
TEST(WakeupLatency, OneSamplePerPeriodAndAVerdictAgainstTheLimit) {
  WakeupLatencySettings s;
  s.period_s = 0.001;
  s.priority = 0;
  s.duration_s = 0.2;
  const WakeupLatencyResult r = measure_wakeup_latency(s);
  EXPECT_EQ(r.hist->count(), 200u);
  EXPECT_GE(r.avg_us, r.min_us);
  s.limit_us = 1e9;
  const CheckItem pass = judge_wakeup_latency(s, r);
  EXPECT_EQ(pass.status, Status::kPass) << pass.reason;
  EXPECT_NE(pass.detail.find("\"histogram_us\": [["), std::string::npos);
  s.limit_us = -1.0;
  EXPECT_EQ(judge_wakeup_latency(s, r).status, Status::kFail);
}

}  // namespace
}  // namespace strider::daemon::check
