#include "drivers/can/virtual/wire.h"

#include <sys/socket.h>
#include <sys/un.h>

#include <cstddef>
#include <cstring>

namespace strider::can::wire {

std::size_t socket_address(const std::string& name, void* out) {
  sockaddr_un* a = static_cast<sockaddr_un*>(out);
  std::memset(a, 0, sizeof(*a));
  a->sun_family = AF_UNIX;
  const std::string path = "strider-vcan/" + name;
  const std::size_t n = path.size() < sizeof(a->sun_path) - 1 ? path.size() : sizeof(a->sun_path) - 1;
  std::memcpy(a->sun_path + 1, path.data(), n);  // sun_path[0] = 0: abstract namespace
  return offsetof(sockaddr_un, sun_path) + 1 + n;
}

}  // namespace strider::can::wire
