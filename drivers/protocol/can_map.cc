#include "drivers/protocol/can_map.h"

#include <set>
#include <stdexcept>

#include "control/yaml/strict_yaml.h"

namespace strider::protocol {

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
  yaml::MapReader root = yaml::YamlFile::load(path).root();
  CanMap m;
  m.controller_node_id = static_cast<uint8_t>(root.integer("controller_node_id", 1, 127));

  // Buses: name -> {socketcan, bitrate, dbitrate}.
  yaml::MapReader buses = root.map("buses");
  if (buses.keys().empty()) root.fail("buses", "expected a non-empty mapping of bus name -> {socketcan, bitrate, dbitrate}");
  std::vector<std::string> bus_names = buses.keys();
  for (const std::string& name : bus_names) {
    yaml::MapReader r = buses.map(name);
    BusSpec b;
    b.name = name;
    b.socketcan = r.string("socketcan");
    b.bitrate = r.integer<uint32_t>("bitrate", 10000, 1000000);
    b.dbitrate = r.integer<uint32_t>("dbitrate", b.bitrate, 8000000);
    r.finish();
    m.buses.push_back(b);
  }
  buses.finish();

  // Nodes: name -> {bus, node_id, kind}; a node id is unique on its bus.
  yaml::MapReader nodes = root.map("nodes");
  std::set<std::pair<int, int>> used;  // (bus, node id)
  for (const std::string& name : nodes.keys()) {
    yaml::MapReader r = nodes.map(name);
    NodeSpec n;
    n.name = name;
    const std::string bus = r.one_of("bus", bus_names);
    n.bus = m.find_bus(bus);
    n.node_id = static_cast<uint8_t>(r.integer("node_id", 1, 127));
    const std::string kind = r.one_of("kind", {"valve", "foot_motor", "imu"});
    n.kind = kind == "valve" ? NodeKind::kValve : kind == "foot_motor" ? NodeKind::kFootMotor : NodeKind::kImu;
    if (n.node_id == m.controller_node_id)
      r.fail("node_id", "expected an id other than controller_node_id, got " + std::to_string(n.node_id));
    if (!used.insert({n.bus, n.node_id}).second)
      r.fail("node_id", "duplicate node id " + std::to_string(n.node_id) + " on bus '" + bus + "'");
    r.finish();
    m.nodes.push_back(n);
  }
  nodes.finish();

  // Legs: name -> {bus, group_id, valves (hip_yaw, hip_roll, hip_pitch, knee), foot}.
  yaml::MapReader legs = root.map("legs");
  for (const std::string& name : legs.keys()) {
    yaml::MapReader r = legs.map(name);
    LegSpec l;
    l.name = name;
    const std::string bus = r.one_of("bus", bus_names);
    l.bus = m.find_bus(bus);
    l.group_id = static_cast<uint8_t>(r.integer("group_id", 1, 127));
    if (used.count({l.bus, l.group_id}) || l.group_id == m.controller_node_id)
      r.fail("group_id", "expected an id no node uses on bus '" + bus + "', got " + std::to_string(l.group_id));
    // What is wrong with `node` as this leg's node of `kind` ("" if nothing).
    auto problem = [&](const std::string& node, NodeKind kind) -> std::string {
      const int i = m.find_node(node);
      if (i < 0) return "expected a node of the map, got '" + node + "'";
      if (m.nodes[i].bus != l.bus) return "expected a node on the leg's bus '" + bus + "', got '" + node + "'";
      if (m.nodes[i].kind != kind)
        return std::string("expected a ") + (kind == NodeKind::kValve ? "valve" : "foot_motor") + " node, got '" + node + "'";
      return "";
    };
    yaml::SequenceReader valves = r.sequence("valves");
    if (valves.size() != kValvesPerLeg)
      valves.fail("expected a list of 4 joint names (hip_yaw, hip_roll, hip_pitch, knee order), got " +
                  std::to_string(valves.size()) + " elements");
    for (int j = 0; j < kValvesPerLeg; ++j) {
      const std::string node = valves.string(j);
      if (const std::string p = problem(node, NodeKind::kValve); !p.empty()) valves.fail(j, p);
      l.valve_nodes[j] = m.find_node(node);
    }
    const std::string foot = r.string("foot");
    if (const std::string p = problem(foot, NodeKind::kFootMotor); !p.empty()) r.fail("foot", p);
    l.foot_node = m.find_node(foot);
    r.finish();
    m.legs.push_back(l);
  }
  legs.finish();
  root.finish();
  return m;
}

std::string bus_uri(const std::string& base_uri, const CanMap& map, int bus) {
  if (bus < 0 || bus >= static_cast<int>(map.buses.size())) throw std::out_of_range("bus_uri: no bus " + std::to_string(bus));
  const BusSpec& b = map.buses[bus];
  if (base_uri == "socketcan" || base_uri == "socketcan:") return "socketcan:" + b.socketcan;
  // "socketcan:IF0,IF1,...": one interface per bus of the map, in the map's order.
  if (base_uri.rfind("socketcan:", 0) == 0 && base_uri.find(',') != std::string::npos) {
    std::vector<std::string> ifaces;
    for (std::size_t a = 10;;) {
      const std::size_t c = base_uri.find(',', a);
      ifaces.push_back(base_uri.substr(a, c == std::string::npos ? std::string::npos : c - a));
      if (c == std::string::npos) break;
      a = c + 1;
    }
    if (ifaces.size() != map.buses.size())
      throw std::invalid_argument("bus_uri: '" + base_uri + "' names " + std::to_string(ifaces.size()) +
                                  " interfaces but the CAN map has " + std::to_string(map.buses.size()) + " buses");
    for (const std::string& i : ifaces)
      if (i.empty()) throw std::invalid_argument("bus_uri: '" + base_uri + "' has an empty interface name");
    return "socketcan:" + ifaces[bus];
  }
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
                              std::to_string(map.buses.size()) + "; use 'socketcan', 'socketcan:IF0,IF1,...' (one interface per bus) or 'virtual:NAME'");
}

}  // namespace strider::protocol
