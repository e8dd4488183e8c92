#pragma once
// The virtual bus hub: a small process per bus name that every node connects to. It
// serialises frames onto one emulated bus (CAN arbitration among the nodes' queue heads:
// lowest id first, ties by connection order; each node's frames in FIFO order), holds the
// bus for each frame's worst-case bit time, applies fault rules and delivers every frame to
// every other node. Started on demand by the first opener (double fork, no exec), it exits
// when no node has been connected for linger_ms. All memory is allocated before the fork.
#include <sys/types.h>

#include <string>

#include "drivers/can/virtual/wire.h"

namespace strider::can {

/// Hub start-up settings (the opener's URI).
struct HubSettings {
  std::string name;
  double bitrate = 1e6;   ///< nominal bit/s, 0 = no timing emulation
  double dbitrate = 5e6;  ///< data bit/s
  int txqueue = 256;      ///< per-node transmit queue (frames)
  uint64_t seed = 1;      ///< fault RNG seed
  int linger_ms = 1000;   ///< exit after this long without nodes
  VirtualFaultRule rule0; ///< URI fault rule (slot 0)
};

/// Tries to start a hub for settings.name in a detached grandchild process. Returns after the
/// child has been forked; the caller then connects (a hub that loses the bind race exits).
/// Returns false if fork failed.
bool spawn_hub(const HubSettings& settings);

}  // namespace strider::can
