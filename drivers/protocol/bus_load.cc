#include "drivers/protocol/bus_load.h"

namespace strider::protocol {

namespace {

void add(BusLoad& bl, FrameKind kind, const std::string& sender, uint8_t node_or_group) {
  const FrameSpec& s = frame_spec(kind);
  BusLoadItem it;
  it.kind = kind;
  it.sender = sender;
  it.cob_id = cob_id(s, node_or_group);
  it.frame_time_us = static_cast<double>(can::frame_time_ns(can::frame_bits(s.fd, s.fd, s.len), bl.bitrate, bl.dbitrate)) * 1e-3;
  it.rate_hz = 1e6 / static_cast<double>(s.period_us);
  it.load = it.frame_time_us * 1e-6 * it.rate_hz;
  bl.total += it.load;
  bl.items.push_back(it);
}

}  // namespace

std::vector<BusLoad> compute_bus_load(const CanMap& map) {
  std::vector<BusLoad> out;
  for (std::size_t b = 0; b < map.buses.size(); ++b) {
    BusLoad bl;
    bl.bus = map.buses[b].name;
    bl.bitrate = map.buses[b].bitrate;
    bl.dbitrate = map.buses[b].dbitrate;
    add(bl, FrameKind::kSync, "controller", 0);
    add(bl, FrameKind::kNmt, "controller", 0);
    add(bl, FrameKind::kHeartbeat, "controller", map.controller_node_id);
    for (const LegSpec& leg : map.legs)
      if (leg.bus == static_cast<int>(b)) add(bl, FrameKind::kLegCommand, "controller", leg.group_id);
    for (const NodeSpec& node : map.nodes) {
      if (node.bus != static_cast<int>(b)) continue;
      add(bl, feedback_kind(node.kind), node.name, node.node_id);
      add(bl, FrameKind::kHeartbeat, node.name, node.node_id);
      add(bl, FrameKind::kEmcy, node.name, node.node_id);
    }
    out.push_back(std::move(bl));
  }
  return out;
}

}  // namespace strider::protocol
