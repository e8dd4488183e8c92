// candump log lines (format / parse) and the strider-candump / strider-canplayer tools:
// what canplayer plays from a log, candump prints back byte-identical, with the log's timing.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <linux/can/error.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "drivers/can/candump_log.h"
#include "tests/support/file_text.h"
#include "tests/support/test_paths.h"

namespace strider::can {
namespace {

TEST(CandumpLog, FormatAndParseRoundTripEveryFrameKind) {
  const std::vector<std::string> lines = {
      "(1702540800.123456) vcan0 123#DEADBEEF",
      "(1702540800.123457) vcan0 080#",
      "(1702540800.200000) can1 1ABCDEF0#0011223344556677",
      "(1702540800.300000) vcan0 321#R",
      "(1702540800.400000) vcan0 191##1000102030405060708090A0B0C0D0E0F",
      "(1702540800.500000) vcan0 211##300000000000000000000000000000000000000000000000000000000000000FF",
      "(1702540800.600000) vcan0 20000040#0000000000000000",
  };
  for (const std::string& l : lines) {
    CandumpRecord r;
    std::string err;
    ASSERT_TRUE(parse_candump_line(l, r, &err)) << l << ": " << err;
    EXPECT_EQ(format_candump_line(r.frame, r.iface), l);
  }
  CandumpRecord r;
  ASSERT_TRUE(parse_candump_line(lines[2], r));
  EXPECT_TRUE(r.frame.is_extended());
  EXPECT_EQ(r.frame.id(), 0x1ABCDEF0u);
  ASSERT_TRUE(parse_candump_line(lines[4], r));
  EXPECT_TRUE(r.frame.fd);
  EXPECT_EQ(r.frame.raw.flags, CANFD_BRS);
  EXPECT_EQ(r.frame.raw.len, 16);
  ASSERT_TRUE(parse_candump_line(lines[6], r));
  EXPECT_TRUE(r.frame.is_error());
  EXPECT_TRUE(r.frame.raw.can_id & CAN_ERR_BUSOFF);
  EXPECT_EQ(r.timestamp_ns, 1702540800600000000LL);
}

TEST(CandumpLog, MalformedLinesAreRejected) {
  for (const std::string& l : std::initializer_list<std::string>{"", "1702540800.1 vcan0 123#00", "(1702540800.1234) vcan0 123#00",
                              "(1702540800.123456) vcan0 1234#00", "(1702540800.123456) vcan0 123#0",
                              "(1702540800.123456) vcan0 123#001122334455667788", "(1702540800.123456) vcan0 800#00",
                              "(1702540800.123456) vcan0 123##1001122334455667788", "(1702540800.123456) vcan0 12G#00",
                              // found by fuzz_candump: seconds that overflow int64 ns, a signed time,
                              // flag bits in an 8-digit id, an interface name with a NUL or too long
                              "(170250040800.123462) can0 123#00", "(-1702540800.123456) can0 123#00",
                              "(+1702540800.123456) can0 123#00", "(1702540800.123456) vcan0 52431678#DEADBEEF",
                              "(1702540800.123456) vcan0 A0000080#0000000000000000",
                              [] {  // the literal's length, NUL included (a byte count read past its end)
                                static constexpr char kNul[] = "(1702540800.123456) ca\0n0 123#00";
                                return std::string(kNul, sizeof(kNul) - 1);
                              }(),
                              "(1702540800.123456) a_very_long_iface0 123#00"}) {
    CandumpRecord r;
    std::string err;
    EXPECT_FALSE(parse_candump_line(l, r, &err)) << l;
    EXPECT_FALSE(err.empty()) << l;
  }
}

pid_t spawn(const std::vector<std::string>& args, const std::string& out, const std::string& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}
int wait_exit(pid_t pid) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}
std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  for (std::string l; std::getline(ss, l);)
    if (!l.empty()) v.push_back(l);
  return v;
}

TEST(CanTools, CandumpPrintsWhatCanplayerPlays) {
  const std::string dir = test::binary_path("tmp");
  ::mkdir(dir.c_str(), 0755);
  const std::string tag = std::to_string(::getpid());
  const std::string log = dir + "/play-" + tag + ".log", out = dir + "/dump-" + tag + ".log",
                    err = dir + "/dump-" + tag + ".err";
  const std::string uri = "virtual:tools" + tag + "?bitrate=1000000&dbitrate=5000000";
  // 12 frames 20 ms apart on "vcan0" (classic, FD with and without BRS, 29-bit, RTR, empty),
  // plus lines of another interface that -i vcan0 must skip.
  std::vector<std::string> played;
  std::ofstream lf(log);
  const char* frames[] = {"080#01", "211##100112233445566778899AABBCCDDEEFF00112233445566778899AABBCCDDEEFF",
                          "191##1000102030405060708090A0B0C0D0E0F", "711#05", "1F334455#DEADBEEF", "321#R", "700#",
                          "181##00C0D0E0F101112131415161718191A1B", "092#0000810000000000", "000#0100",
                          "7FF#FFFFFFFFFFFFFFFF", "080#02"};
  for (int i = 0; i < 12; ++i) {
    char ts[64];
    std::snprintf(ts, sizeof(ts), "(1702540800.%06d) ", 100000 + 20000 * i);
    lf << ts << "vcan0 " << frames[i] << "\n";
    played.push_back(std::string("vcan0 ") + frames[i]);
    if (i % 4 == 0) lf << ts << "can9 123#BADBAD\n";
  }
  lf.close();

  const pid_t dump = spawn({test::binary_path("bin/strider-candump"), uri, "-n", "12", "-T", "3000", "--name", "vcan0"}, out, err);
  for (int i = 0; i < 500 && test::read_text(err).find("listening") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_NE(test::read_text(err).find("listening"), std::string::npos) << test::read_text(err);
  const pid_t play = spawn({test::binary_path("bin/strider-canplayer"), uri, log, "-i", "vcan0"}, dir + "/play.out",
                           dir + "/play.err");
  EXPECT_EQ(wait_exit(play), 0) << test::read_text(dir + "/play.err");
  EXPECT_EQ(wait_exit(dump), 0) << test::read_text(err);

  const std::vector<std::string> dumped = split_lines(test::read_text(out));
  ASSERT_EQ(dumped.size(), played.size()) << test::read_text(out);
  std::vector<int64_t> t;
  for (std::size_t i = 0; i < dumped.size(); ++i) {
    EXPECT_EQ(dumped[i].substr(dumped[i].find(')') + 2), played[i]);  // byte-identical frames, same order
    CandumpRecord r;
    ASSERT_TRUE(parse_candump_line(dumped[i], r));
    t.push_back(r.timestamp_ns);
  }
  // Timing kept: 11 gaps of 20 ms = 220 ms. The player sleeps to absolute deadlines, so
  // scheduling jitter does not accumulate; allow 15 ms for a busy 2-core machine.
  EXPECT_NEAR(static_cast<double>(t.back() - t.front()) * 1e-6, 220.0, 15.0);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GT(t[i], t[i - 1]);
}

TEST(CanTools, CanplayerNamesTheBadLine) {
  const std::string dir = test::binary_path("tmp");
  ::mkdir(dir.c_str(), 0755);
  const std::string log = dir + "/bad-" + std::to_string(::getpid()) + ".log";
  std::ofstream(log) << "(1702540800.100000) vcan0 123#00\n(1702540800.1) vcan0 123#00\n";
  const pid_t play = spawn({test::binary_path("bin/strider-canplayer"), "virtual:bad?bitrate=0", log}, dir + "/bad.out",
                           dir + "/bad.err");
  EXPECT_EQ(wait_exit(play), 1);
  EXPECT_NE(test::read_text(dir + "/bad.err").find(":2:"), std::string::npos) << test::read_text(dir + "/bad.err");
}

}  // namespace
}  // namespace strider::can
