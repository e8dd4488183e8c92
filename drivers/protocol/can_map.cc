#include "drivers/protocol/can_map.h"

#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>

namespace strider::protocol {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& what) {
  throw std::runtime_error(file + ": key '" + key + "': " + what);
}

YAML::Node need(const YAML::Node& parent, const std::string& name, const std::string& file, const std::string& key) {
  const YAML::Node n = parent[name];
  if (!n) fail(file, key + name, "missing (required)");
  return n;
}

template <typename T>
T scalar(const YAML::Node& n, const std::string& file, const std::string& key, const std::string& expect) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(file, key, "expected " + expect);
  }
}

uint8_t id_in(const YAML::Node& n, const std::string& file, const std::string& key, int lo, int hi) {
  const int v = scalar<int>(n, file, key, "an integer");
  if (v < lo || v > hi) fail(file, key, "expected an id in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + std::to_string(v));
  return static_cast<uint8_t>(v);
}

}  // namespace

int CanMap::find_node(const std::string& name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

int CanMap::find_bus(const std::string& name) const {
  for (std::size_t i = 0; i < buses.size(); ++i)
    if (buses[i].name == name) return static_cast<int>(i);
  return -1;
}

CanMap load_can_map(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot load CAN map: " + e.what());
  }
  CanMap m;
  m.controller_node_id = id_in(need(root, "controller_node_id", path, ""), path, "controller_node_id", 1, 127);

  const YAML::Node buses = need(root, "buses", path, "");
  if (!buses.IsMap() || buses.size() == 0) fail(path, "buses", "expected a non-empty map of bus name -> {socketcan, bitrate, dbitrate}");
  for (const auto& kv : buses) {
    BusSpec b;
    b.name = kv.first.as<std::string>();
    const std::string k = "buses." + b.name + ".";
    b.socketcan = scalar<std::string>(need(kv.second, "socketcan", path, k), path, k + "socketcan", "an interface name");
    b.bitrate = scalar<uint32_t>(need(kv.second, "bitrate", path, k), path, k + "bitrate", "bit/s (unsigned)");
    b.dbitrate = scalar<uint32_t>(need(kv.second, "dbitrate", path, k), path, k + "dbitrate", "bit/s (unsigned)");
    if (b.bitrate < 10000 || b.bitrate > 1000000) fail(path, k + "bitrate", "expected 10000..1000000 bit/s");
    if (b.dbitrate < b.bitrate || b.dbitrate > 8000000) fail(path, k + "dbitrate", "expected bitrate..8000000 bit/s");
    m.buses.push_back(b);
  }

  const YAML::Node nodes = need(root, "nodes", path, "");
  if (!nodes.IsMap()) fail(path, "nodes", "expected a map of node name -> {bus, node_id, kind}");
  std::set<std::pair<int, int>> used;  // (bus, node id)
  for (const auto& kv : nodes) {
    NodeSpec n;
    n.name = kv.first.as<std::string>();
    const std::string k = "nodes." + n.name + ".";
    const std::string bus = scalar<std::string>(need(kv.second, "bus", path, k), path, k + "bus", "a bus name");
    n.bus = m.find_bus(bus);
    if (n.bus < 0) fail(path, k + "bus", "expected one of the buses, got '" + bus + "'");
    n.node_id = id_in(need(kv.second, "node_id", path, k), path, k + "node_id", 1, 127);
    const std::string kind = scalar<std::string>(need(kv.second, "kind", path, k), path, k + "kind", "valve|foot_motor|imu");
    if (kind == "valve") n.kind = NodeKind::kValve;
    else if (kind == "foot_motor") n.kind = NodeKind::kFootMotor;
    else if (kind == "imu") n.kind = NodeKind::kImu;
    else fail(path, k + "kind", "expected valve|foot_motor|imu, got '" + kind + "'");
    if (n.node_id == m.controller_node_id) fail(path, k + "node_id", "collides with controller_node_id");
    if (!used.insert({n.bus, n.node_id}).second) fail(path, k + "node_id", "duplicate node id on bus '" + bus + "'");
    m.nodes.push_back(n);
  }

  const YAML::Node legs = need(root, "legs", path, "");
  if (!legs.IsMap()) fail(path, "legs", "expected a map of leg name -> {bus, group_id, valves, foot}");
  for (const auto& kv : legs) {
    LegSpec l;
    l.name = kv.first.as<std::string>();
    const std::string k = "legs." + l.name + ".";
    const std::string bus = scalar<std::string>(need(kv.second, "bus", path, k), path, k + "bus", "a bus name");
    l.bus = m.find_bus(bus);
    if (l.bus < 0) fail(path, k + "bus", "expected one of the buses, got '" + bus + "'");
    l.group_id = id_in(need(kv.second, "group_id", path, k), path, k + "group_id", 1, 127);
    if (used.count({l.bus, l.group_id}) || l.group_id == m.controller_node_id)
      fail(path, k + "group_id", "must not be a node id in use on bus '" + bus + "'");
    const YAML::Node valves = need(kv.second, "valves", path, k);
    if (!valves.IsSequence() || valves.size() != kValvesPerLeg)
      fail(path, k + "valves", "expected a list of 4 joint names (hip_yaw, hip_roll, hip_pitch, knee order)");
    auto node_on_leg = [&](const std::string& name, const std::string& key, NodeKind kind) {
      const int i = m.find_node(name);
      if (i < 0) fail(path, key, "names no node: '" + name + "'");
      if (m.nodes[i].bus != l.bus) fail(path, key, "node '" + name + "' is on another bus than the leg");
      if (m.nodes[i].kind != kind) fail(path, key, "node '" + name + "' has the wrong kind");
      return i;
    };
    for (int j = 0; j < kValvesPerLeg; ++j)
      l.valve_nodes[j] = node_on_leg(scalar<std::string>(valves[j], path, k + "valves", "a joint name"),
                                     k + "valves[" + std::to_string(j) + "]", NodeKind::kValve);
    l.foot_node = node_on_leg(scalar<std::string>(need(kv.second, "foot", path, k), path, k + "foot", "a joint name"),
                              k + "foot", NodeKind::kFootMotor);
    m.legs.push_back(l);
  }
  return m;
}

std::string bus_uri(const std::string& base_uri, const CanMap& map, int bus) {
  if (bus < 0 || bus >= static_cast<int>(map.buses.size())) throw std::out_of_range("bus_uri: no bus " + std::to_string(bus));
  const BusSpec& b = map.buses[bus];
  if (base_uri == "socketcan" || base_uri == "socketcan:") return "socketcan:" + b.socketcan;
  if (base_uri.rfind("virtual:", 0) == 0) {
    const auto q = base_uri.find('?');
    std::string name = base_uri.substr(0, q) + "-" + b.name;
    std::string query = q == std::string::npos ? std::string() : base_uri.substr(q + 1);
    auto has = [&](const std::string& key) {
      return query.rfind(key + "=", 0) == 0 || query.find("&" + key + "=") != std::string::npos;
    };
    auto append = [&](const char* key, uint32_t value) {
      if (!query.empty()) query.push_back('&');
      query.append(key).append("=").append(std::to_string(value));
    };
    if (!has("bitrate")) append("bitrate", b.bitrate);
    if (!has("dbitrate")) append("dbitrate", b.dbitrate);
    return name + "?" + query;
  }
  if (map.buses.size() == 1) return base_uri;
  throw std::invalid_argument("bus_uri: '" + base_uri + "' names one bus but the CAN map has " +
                              std::to_string(map.buses.size()) + "; use 'socketcan' or 'virtual:NAME'");
}

}  // namespace strider::protocol
