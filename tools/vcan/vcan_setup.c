/* strider-vcan-setup: create a virtual CAN interface over rtnetlink, set its
 * MTU and transmit queue length, bring it up and report what the kernel holds.
 *
 * Why: busybox `ip` cannot create links of kind "vcan", and the qemu VM of
 * scripts/vcan-vm has nothing but busybox, so this small static program does
 * the one `ip link add dev vcan0 type vcan mtu 72 txqueuelen N && ip link set
 * vcan0 up` the SocketCAN tests need. Built with -static (no loader, no libs).
 *
 * Usage: strider-vcan-setup [--mtu BYTES] [--txqueuelen FRAMES] [--no-up] IFACE
 *   --mtu 72 (CANFD_MTU) makes the link CAN FD capable, 16 (CAN_MTU) classic.
 *   --txqueuelen must be set before the link goes up: the qdisc is chosen at
 *   open time (0 = noqueue, N > 0 = pfifo_fast of N frames).
 * Exit status 0 on success, 1 on any netlink error (message on stderr), 2 on
 * bad usage. The final state is printed as "IFACE: mtu M txqueuelen Q up|down".
 */
#define _GNU_SOURCE
#include <errno.h>
#include <linux/if.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

enum { kBufBytes = 8192 };

/* One netlink request under construction: header, ifinfomsg, attributes. */
struct request {
  union {
    struct nlmsghdr hdr;
    char bytes[kBufBytes];
  } u;
};

static struct nlattr *add_attr(struct nlmsghdr *hdr, unsigned short type, const void *data,
                               size_t len) {
  struct nlattr *attr = (struct nlattr *)((char *)hdr + NLMSG_ALIGN(hdr->nlmsg_len));
  attr->nla_type = type;
  attr->nla_len = (unsigned short)(NLA_HDRLEN + len);
  if (len > 0) memcpy((char *)attr + NLA_HDRLEN, data, len);
  hdr->nlmsg_len = NLMSG_ALIGN(hdr->nlmsg_len) + NLA_ALIGN(attr->nla_len);
  return attr;
}

/* Closes a nested attribute opened by add_attr(..., NULL, 0). */
static void end_nest(struct nlmsghdr *hdr, struct nlattr *nest) {
  nest->nla_len = (unsigned short)((char *)hdr + hdr->nlmsg_len - (char *)nest);
}

static struct ifinfomsg *start_link_msg(struct request *req, unsigned short type,
                                        unsigned short flags) {
  memset(req, 0, sizeof(*req));
  req->u.hdr.nlmsg_len = NLMSG_LENGTH(sizeof(struct ifinfomsg));
  req->u.hdr.nlmsg_type = type;
  req->u.hdr.nlmsg_flags = (unsigned short)(NLM_F_REQUEST | flags);
  struct ifinfomsg *ifi = (struct ifinfomsg *)NLMSG_DATA(&req->u.hdr);
  ifi->ifi_family = AF_UNSPEC;
  return ifi;
}

/* Sends req and reads the answer into reply; returns 0, or -errno from the
 * kernel's NLMSG_ERROR (which carries the ack when NLM_F_ACK is set). */
static int transact(int fd, struct request *req, struct request *reply, const char *what) {
  static unsigned seq = 1;
  req->u.hdr.nlmsg_seq = seq++;
  if (send(fd, req, req->u.hdr.nlmsg_len, 0) < 0) {
    fprintf(stderr, "strider-vcan-setup: %s: send: %s\n", what, strerror(errno));
    return -errno;
  }
  ssize_t n = recv(fd, reply, sizeof(*reply), 0);
  if (n < 0) {
    fprintf(stderr, "strider-vcan-setup: %s: recv: %s\n", what, strerror(errno));
    return -errno;
  }
  struct nlmsghdr *hdr = &reply->u.hdr;
  if (!NLMSG_OK(hdr, (unsigned)n)) {
    fprintf(stderr, "strider-vcan-setup: %s: truncated netlink reply\n", what);
    return -EPROTO;
  }
  if (hdr->nlmsg_type == NLMSG_ERROR) {
    const struct nlmsgerr *err = (const struct nlmsgerr *)NLMSG_DATA(hdr);
    if (err->error != 0) {
      fprintf(stderr, "strider-vcan-setup: %s: %s\n", what, strerror(-err->error));
    }
    return err->error;
  }
  return 0;
}

/* Creates IFACE of kind vcan with the given MTU (0 = kernel default) and
 * txqueuelen (-1 = kernel default). */
static int create_vcan(int fd, const char *iface, unsigned mtu, long txqlen) {
  struct request req, reply;
  start_link_msg(&req, RTM_NEWLINK, NLM_F_CREATE | NLM_F_EXCL | NLM_F_ACK);
  add_attr(&req.u.hdr, IFLA_IFNAME, iface, strlen(iface) + 1);
  if (mtu > 0) add_attr(&req.u.hdr, IFLA_MTU, &mtu, sizeof(mtu));
  if (txqlen >= 0) {
    uint32_t q = (uint32_t)txqlen;
    add_attr(&req.u.hdr, IFLA_TXQLEN, &q, sizeof(q));
  }
  struct nlattr *info = add_attr(&req.u.hdr, IFLA_LINKINFO, NULL, 0);
  add_attr(&req.u.hdr, IFLA_INFO_KIND, "vcan", strlen("vcan"));
  end_nest(&req.u.hdr, info);
  return transact(fd, &req, &reply, "create link (is the vcan module loaded?)");
}

static int set_up(int fd, const char *iface) {
  struct request req, reply;
  struct ifinfomsg *ifi = start_link_msg(&req, RTM_NEWLINK, NLM_F_ACK);
  ifi->ifi_flags = IFF_UP;
  ifi->ifi_change = IFF_UP;
  add_attr(&req.u.hdr, IFLA_IFNAME, iface, strlen(iface) + 1);
  return transact(fd, &req, &reply, "set link up");
}

/* Reads back MTU, txqueuelen and the up flag as the kernel reports them. */
static int report(int fd, const char *iface, int *is_up) {
  struct request req, reply;
  start_link_msg(&req, RTM_GETLINK, 0);
  add_attr(&req.u.hdr, IFLA_IFNAME, iface, strlen(iface) + 1);
  int rc = transact(fd, &req, &reply, "get link");
  if (rc != 0) return rc;
  if (reply.u.hdr.nlmsg_type != RTM_NEWLINK) {
    fprintf(stderr, "strider-vcan-setup: get link: unexpected reply type %u\n",
            reply.u.hdr.nlmsg_type);
    return -EPROTO;
  }
  const struct ifinfomsg *ifi = (const struct ifinfomsg *)NLMSG_DATA(&reply.u.hdr);
  unsigned mtu = 0, txqlen = 0;
  int left = (int)reply.u.hdr.nlmsg_len - (int)NLMSG_LENGTH(sizeof(*ifi));
  for (const struct rtattr *a = IFLA_RTA(ifi); RTA_OK(a, left); a = RTA_NEXT(a, left)) {
    if (a->rta_type == IFLA_MTU) memcpy(&mtu, RTA_DATA(a), sizeof(mtu));
    if (a->rta_type == IFLA_TXQLEN) memcpy(&txqlen, RTA_DATA(a), sizeof(txqlen));
  }
  *is_up = (ifi->ifi_flags & IFF_UP) != 0;
  printf("%s: mtu %u txqueuelen %u %s\n", iface, mtu, txqlen, *is_up ? "up" : "down");
  return 0;
}

static int usage(void) {
  fprintf(stderr,
          "usage: strider-vcan-setup [--mtu BYTES] [--txqueuelen FRAMES] [--no-up] IFACE\n"
          "  creates IFACE of kind vcan over rtnetlink, then brings it up\n"
          "  --mtu 72 = CAN FD capable (CANFD_MTU), 16 = classic CAN only (CAN_MTU)\n");
  return 2;
}

static int parse_number(const char *text, long max, long *out) {
  char *end = NULL;
  errno = 0;
  long v = strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < 0 || v > max) return -1;
  *out = v;
  return 0;
}

int main(int argc, char **argv) {
  long mtu = 0, txqlen = -1;
  int bring_up = 1;
  const char *iface = NULL;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--mtu") == 0 && i + 1 < argc) {
      if (parse_number(argv[++i], 65535, &mtu) != 0) return usage();
    } else if (strcmp(argv[i], "--txqueuelen") == 0 && i + 1 < argc) {
      if (parse_number(argv[++i], 1000000, &txqlen) != 0) return usage();
    } else if (strcmp(argv[i], "--no-up") == 0) {
      bring_up = 0;
    } else if (argv[i][0] != '-' && iface == NULL) {
      iface = argv[i];
    } else {
      return usage();
    }
  }
  if (iface == NULL || strlen(iface) >= IFNAMSIZ) return usage();

  int fd = socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
  if (fd < 0) {
    fprintf(stderr, "strider-vcan-setup: netlink socket: %s\n", strerror(errno));
    return 1;
  }
  int is_up = 0;
  int rc = create_vcan(fd, iface, (unsigned)mtu, txqlen);
  if (rc == 0 && bring_up) rc = set_up(fd, iface);
  if (rc == 0) rc = report(fd, iface, &is_up);
  close(fd);
  if (rc == 0 && bring_up && !is_up) {
    fprintf(stderr, "strider-vcan-setup: %s did not come up\n", iface);
    return 1;
  }
  return rc == 0 ? 0 : 1;
}
