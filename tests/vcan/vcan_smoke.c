/* vcan_smoke: independent check of the kernel vcan interface that
 * scripts/vcan-vm sets up, before any strider code is trusted on it.
 *
 * Runs inside the VM (ctest test vcan_smoke); uses only raw CAN sockets and
 * can-utils, never strider's drivers, so a failure here points at the harness
 * or the kernel, not at the SocketCAN backend. Checks, on $STRIDER_CAN_IFACE
 * (default vcan0):
 *   1. raw socket -> raw socket: a frame arrives intact, and an ID filter
 *      drops a frame that does not match it;
 *   2. the interface is CAN FD capable (MTU 72) and a 64-byte FD frame passes;
 *   3. cansend (can-utils) -> raw socket, classic and FD;
 *   4. raw socket -> candump (can-utils);
 *   5. with STRIDER_VCAN_EXPECT_ENOBUFS=1 (run under scripts/vcan-vm
 *      --txqueuelen 1 --tx-rate F): a write flood on a non-blocking socket
 *      gets ENOBUFS, and once the queue has drained, writes succeed again.
 * Exit status 0 when all pass, 1 otherwise (each failure printed).
 */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static int g_failures = 0;
static const char *g_iface = "vcan0";

#define CHECK(cond, ...)                                          \
  do {                                                            \
    if (!(cond)) {                                                \
      fprintf(stderr, "FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond); \
      fprintf(stderr, __VA_ARGS__);                               \
      fprintf(stderr, "\n");                                      \
      ++g_failures;                                               \
    }                                                             \
  } while (0)

/* Receive waits, in ms. The VM runs under software emulation (TCG), where a
 * loopback frame takes well under 10 ms; 2 s is generous, and a missing frame
 * costs only this long. The "nothing else arrives" wait is shorter because it
 * follows a frame sent earlier than the one already received. */
enum { kRecvWaitMs = 2000, kQuietWaitMs = 200 };

/* Opens a raw CAN socket bound to g_iface; fd_frames enables CAN FD frames. */
static int open_raw(int fd_frames) {
  int s = socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (s < 0) {
    fprintf(stderr, "socket(PF_CAN): %s\n", strerror(errno));
    exit(1);
  }
  if (fd_frames && setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &fd_frames, sizeof(fd_frames)) != 0) {
    fprintf(stderr, "CAN_RAW_FD_FRAMES: %s\n", strerror(errno));
    exit(1);
  }
  struct sockaddr_can addr;
  memset(&addr, 0, sizeof(addr));
  addr.can_family = AF_CAN;
  addr.can_ifindex = (int)if_nametoindex(g_iface);
  if (addr.can_ifindex == 0 || bind(s, (struct sockaddr *)&addr, sizeof(addr)) != 0) {
    fprintf(stderr, "bind to %s: %s\n", g_iface, strerror(errno));
    exit(1);
  }
  return s;
}

/* Accepts only standard-frame ID `id` on socket s. */
static void filter_only(int s, canid_t id) {
  struct can_filter f = {.can_id = id, .can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG};
  if (setsockopt(s, SOL_CAN_RAW, CAN_RAW_FILTER, &f, sizeof(f)) != 0) {
    fprintf(stderr, "CAN_RAW_FILTER: %s\n", strerror(errno));
    exit(1);
  }
}

/* Reads one frame (classic or FD) within wait_ms; returns bytes read, 0 on timeout. */
static ssize_t recv_frame(int s, struct canfd_frame *frame, int wait_ms) {
  struct pollfd p = {.fd = s, .events = POLLIN};
  memset(frame, 0, sizeof(*frame));
  if (poll(&p, 1, wait_ms) <= 0) return 0;
  return read(s, frame, sizeof(*frame));
}

static void check_raw_to_raw_with_filter(void) {
  int before = g_failures;
  int tx = open_raw(0), rx = open_raw(0);
  filter_only(rx, 0x123);
  struct can_frame other = {.can_id = 0x321, .can_dlc = 1, .data = {0x55}};
  struct can_frame wanted = {.can_id = 0x123, .can_dlc = 4, .data = {0xDE, 0xAD, 0xBE, 0xEF}};
  CHECK(write(tx, &other, sizeof(other)) == (ssize_t)sizeof(other), "write 0x321: %s", strerror(errno));
  CHECK(write(tx, &wanted, sizeof(wanted)) == (ssize_t)sizeof(wanted), "write 0x123: %s", strerror(errno));

  /* Frames arrive in send order, so without the filter 0x321 would come first. */
  struct canfd_frame got;
  ssize_t n = recv_frame(rx, &got, kRecvWaitMs);
  CHECK(n == (ssize_t)CAN_MTU, "expected a classic frame, read %zd bytes", n);
  CHECK(got.can_id == 0x123, "filter let through id 0x%X", (unsigned)got.can_id);
  CHECK(got.len == 4 && memcmp(got.data, wanted.data, 4) == 0, "payload of 0x123 corrupted");
  n = recv_frame(rx, &got, kQuietWaitMs);
  CHECK(n == 0, "filtered socket received another frame, id 0x%X", (unsigned)got.can_id);
  close(tx);
  close(rx);
  printf("raw -> raw with ID filter: %s\n", g_failures > before ? "FAILED" : "ok");
}

static void check_fd_frame(void) {
  int before = g_failures;
  int tx = open_raw(1), rx = open_raw(1);
  struct ifreq ifr;
  memset(&ifr, 0, sizeof(ifr));
  snprintf(ifr.ifr_name, sizeof(ifr.ifr_name), "%s", g_iface);
  CHECK(ioctl(tx, SIOCGIFMTU, &ifr) == 0 && ifr.ifr_mtu == (int)CANFD_MTU,
        "%s MTU is %d, expected CANFD_MTU %d", g_iface, ifr.ifr_mtu, (int)CANFD_MTU);

  struct canfd_frame sent;
  memset(&sent, 0, sizeof(sent));
  sent.can_id = 0x1F0;
  sent.len = CANFD_MAX_DLEN;
  sent.flags = CANFD_BRS;
  for (int i = 0; i < CANFD_MAX_DLEN; ++i) sent.data[i] = (unsigned char)(3 * i + 1);
  CHECK(write(tx, &sent, sizeof(sent)) == (ssize_t)CANFD_MTU, "write FD frame: %s", strerror(errno));
  struct canfd_frame got;
  ssize_t n = recv_frame(rx, &got, kRecvWaitMs);
  CHECK(n == (ssize_t)CANFD_MTU, "expected an FD frame, read %zd bytes", n);
  CHECK(got.can_id == sent.can_id && got.len == CANFD_MAX_DLEN &&
            memcmp(got.data, sent.data, CANFD_MAX_DLEN) == 0,
        "FD frame changed on the way (id 0x%X len %u)", (unsigned)got.can_id, got.len);
  close(tx);
  close(rx);
  printf("CAN FD 64-byte frame: %s\n", g_failures > before ? "FAILED" : "ok");
}

/* Runs argv to completion; returns its exit status (or -1). */
static int run(char *const argv[]) {
  pid_t pid = fork();
  if (pid == 0) {
    execvp(argv[0], argv);
    fprintf(stderr, "exec %s: %s\n", argv[0], strerror(errno));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void check_cansend_to_raw(void) {
  int before = g_failures;
  int rx = open_raw(1);
  filter_only(rx, 0x1A5);
  char iface[IFNAMSIZ];
  snprintf(iface, sizeof(iface), "%s", g_iface);

  char classic[] = "1A5#0102030405060708";
  char *argv_classic[] = {"cansend", iface, classic, NULL};
  CHECK(run(argv_classic) == 0, "cansend %s failed", classic);
  struct canfd_frame got;
  ssize_t n = recv_frame(rx, &got, kRecvWaitMs);
  const unsigned char want[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  CHECK(n == (ssize_t)CAN_MTU && got.can_id == 0x1A5 && got.len == 8 && memcmp(got.data, want, 8) == 0,
        "frame from cansend: %zd bytes, id 0x%X len %u", n, (unsigned)got.can_id, got.len);

  /* FD frame, flags nibble 1 = BRS; 12 bytes is a valid FD length. */
  char fd[] = "1A5##1112233445566778899AABBCC";
  char *argv_fd[] = {"cansend", iface, fd, NULL};
  CHECK(run(argv_fd) == 0, "cansend %s failed", fd);
  n = recv_frame(rx, &got, kRecvWaitMs);
  const unsigned char want_fd[12] = {0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88, 0x99, 0xAA, 0xBB, 0xCC};
  CHECK(n == (ssize_t)CANFD_MTU && got.can_id == 0x1A5 && got.len == 12 && (got.flags & CANFD_BRS) &&
            memcmp(got.data, want_fd, 12) == 0,
        "FD frame from cansend: %zd bytes, id 0x%X len %u flags 0x%X", n, (unsigned)got.can_id,
        got.len, got.flags);
  close(rx);
  printf("cansend -> raw socket (classic, FD): %s\n", g_failures > before ? "FAILED" : "ok");
}

static void check_raw_to_candump(void) {
  int before = g_failures;
  int out[2];
  if (pipe(out) != 0) exit(1);
  char spec[IFNAMSIZ + 16];
  snprintf(spec, sizeof(spec), "%s,2B6:7FF", g_iface);
  pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    close(out[1]);
    execlp("candump", "candump", "-L", "-n", "1", spec, (char *)NULL);
    _exit(127);
  }
  close(out[1]);

  /* candump may not have bound its socket yet, so resend until it prints. */
  int tx = open_raw(0);
  struct can_frame frame = {.can_id = 0x2B6, .can_dlc = 3, .data = {0xC0, 0xFF, 0xEE}};
  char line[256] = {0};
  size_t used = 0;
  struct pollfd p = {.fd = out[0], .events = POLLIN};
  for (int attempt = 0; attempt < 100 && strchr(line, '\n') == NULL; ++attempt) {
    if (write(tx, &frame, sizeof(frame)) != (ssize_t)sizeof(frame)) break;
    if (poll(&p, 1, 100) > 0) {
      ssize_t n = read(out[0], line + used, sizeof(line) - 1 - used);
      if (n <= 0) break;
      used += (size_t)n;
    }
  }
  int status = 0;
  if (strchr(line, '\n') == NULL) kill(pid, SIGTERM);
  waitpid(pid, &status, 0);
  close(out[0]);
  close(tx);
  /* candump -L prints "(seconds.micros) IFACE ID#DATA". */
  char expect[64];
  snprintf(expect, sizeof(expect), ") %s 2B6#C0FFEE\n", g_iface);
  CHECK(strstr(line, expect) != NULL, "candump printed '%s', expected '...%s'", line, expect);
  CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0, "candump did not exit cleanly");
  printf("raw socket -> candump: %s\n", g_failures > before ? "FAILED" : "ok");
}

static void check_enobufs_on_full_queue(void) {
  int before = g_failures;
  int tx = open_raw(0);
  CHECK(fcntl(tx, F_SETFL, fcntl(tx, F_GETFL) | O_NONBLOCK) == 0, "O_NONBLOCK: %s", strerror(errno));
  /* 10 000 back-to-back writes take a few ms even under TCG, far faster than
   * a tx-rate of ~1000 frames/s drains a one-frame queue. */
  struct can_frame frame = {.can_id = 0x7F0, .can_dlc = 8};
  int sent = 0, enobufs = 0, other = 0;
  for (int i = 0; i < 10000; ++i) {
    if (write(tx, &frame, sizeof(frame)) == (ssize_t)sizeof(frame)) ++sent;
    else if (errno == ENOBUFS) ++enobufs;
    else ++other;
  }
  CHECK(enobufs > 0, "no ENOBUFS in 10000 writes (%d sent, %d other errors)", sent, other);
  CHECK(other == 0, "%d writes failed with errors other than ENOBUFS", other);
  /* A one-frame queue at >= 100 frames/s is empty again after 0.5 s. */
  struct timespec pause = {.tv_sec = 0, .tv_nsec = 500000000L};
  nanosleep(&pause, NULL);
  CHECK(write(tx, &frame, sizeof(frame)) == (ssize_t)sizeof(frame), "write after drain: %s",
        strerror(errno));
  close(tx);
  printf("full tx queue -> ENOBUFS (%d of 10000 writes), then drains: %s\n", enobufs,
         g_failures > before ? "FAILED" : "ok");
}

int main(void) {
  const char *env = getenv("STRIDER_CAN_IFACE");
  if (env != NULL && *env != '\0') g_iface = env;
  printf("vcan_smoke on %s\n", g_iface);
  check_raw_to_raw_with_filter();
  check_fd_frame();
  check_cansend_to_raw();
  check_raw_to_candump();
  const char *expect_enobufs = getenv("STRIDER_VCAN_EXPECT_ENOBUFS");
  if (expect_enobufs != NULL && strcmp(expect_enobufs, "1") == 0) check_enobufs_on_full_queue();
  printf("vcan_smoke: %s (%d failure%s)\n", g_failures ? "FAILED" : "PASSED", g_failures,
         g_failures == 1 ? "" : "s");
  return g_failures ? 1 : 0;
}
