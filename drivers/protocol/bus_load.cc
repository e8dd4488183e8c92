#include "drivers/protocol/bus_load.h"

namespace strider::protocol {

FrameBits frame_bits(bool fd, bool brs, unsigned len, bool extended_id) {
  const double n = len;
  if (!fd) {
    // Classic: SOF + ID(11) + RTR + IDE + r0 + DLC(4) + data + CRC(15) = 34 + 8n stuffable bits
    // (54 + 8n with a 29-bit id), worst case one stuff bit per 4 after the first; then CRC delimiter,
    // ACK slot + delimiter, EOF(7) and intermission(3) = 13 unstuffed bits.
    const double stuffable = (extended_id ? 54.0 : 34.0) + 8.0 * n;
    const double stuff = static_cast<double>(static_cast<int>((stuffable - 1.0) / 4.0));
    return {stuffable + stuff + 13.0, 0.0};
  }
  // CAN FD, base format: arbitration SOF + ID(11) + RRS + IDE + FDF + res + BRS = 17 bits
  // (36 with a 29-bit id: + SRR, IDE, 18 id bits, RRS) at the nominal rate;
  // data phase ESI + DLC(4) + data, dynamically stuffed; then the stuff count (4) and CRC
  // (17 bits up to 16 bytes, 21 above) with one fixed stuff bit every 4 bits (and before
  // the stuff count): ceil((4 + crc) / 4) of them; CRC delimiter; then ACK slot + delimiter,
  // EOF(7), intermission(3) = 12 nominal bits. Stuffing is bounded separately in the
  // arbitration and data regions, which over-counts by at most one bit.
  const double arb = extended_id ? 36.0 : 17.0;
  const double arb_stuffed = arb + static_cast<double>(static_cast<int>((arb - 1.0) / 4.0));
  const double dyn = 5.0 + 8.0 * n;
  const double dyn_stuffed = dyn + static_cast<double>(static_cast<int>(dyn / 4.0));
  const double crc = len > 16 ? 21.0 : 17.0;
  const double fixed_stuff = static_cast<double>(static_cast<int>((4.0 + crc + 3.0) / 4.0));
  const double data_phase = dyn_stuffed + 4.0 + crc + fixed_stuff + 1.0;  // + CRC delimiter
  const double tail = 12.0;
  if (!brs) return {arb_stuffed + data_phase + tail, 0.0};
  return {arb_stuffed + tail, data_phase};
}

double frame_time_s(const FrameBits& b, double bitrate, double dbitrate) {
  return b.nominal_bits / bitrate + (b.data_bits > 0 ? b.data_bits / dbitrate : 0.0);
}

namespace {

void add(BusLoad& bl, FrameKind kind, const std::string& sender, uint8_t node_or_group) {
  const FrameSpec& s = frame_spec(kind);
  BusLoadItem it;
  it.kind = kind;
  it.sender = sender;
  it.cob_id = cob_id(s, node_or_group);
  it.frame_time_us = frame_time_s(frame_bits(s.fd, s.fd, s.len), bl.bitrate, bl.dbitrate) * 1e6;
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
