// A valve command outside [-1, 1] never reaches the bus, whatever the controller computes
// (NaN, inf, 1e9): the LEG_CMD encoder saturates and refuses non-finite values, and
// RobotBus::send_commands sends NaN / inf as 0 (spool centred) and counts them. Checked on
// the frames a second node of the virtual bus receives, decoded independently of RobotBus.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/open_can_bus.h"
#include "drivers/protocol/can_map.h"
#include "drivers/protocol/cia408.h"
#include "drivers/protocol/codecs.h"
#include "drivers/robot/robot_bus.h"
#include "tests/support/test_paths.h"

namespace strider::drivers {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(LegCommandEncoder, SaturatesToPlusMinusOneAndRefusesNonFinite) {
  for (const double v : {1e9, -1e9, 1.0001, -3.0, 1e300}) {  // 1.0001: 3 LSB past full scale
    protocol::LegCommand m;
    m.valve[2].spool_setpoint = v;
    can::CanFrame f;
    EXPECT_EQ(protocol::encode(m, 0x10, f), protocol::CodecError::kOutOfRange) << v;
    protocol::LegCommand back;
    ASSERT_EQ(protocol::decode(f, 0x10, back), protocol::CodecError::kOk) << v;
    EXPECT_EQ(back.valve[2].spool_setpoint, v > 0 ? 1.0 : -1.0) << v;
  }
  for (const double v : {kNaN, kInf, -kInf}) {
    protocol::LegCommand m;
    m.valve[0].spool_setpoint = v;
    can::CanFrame f;
    EXPECT_EQ(protocol::encode(m, 0x10, f), protocol::CodecError::kNotFinite) << v;
  }
}

TEST(RobotBusCommands, NoSpoolOutsidePlusMinusOneReachesTheBus) {
  const protocol::CanMap map = protocol::load_can_map(test::source_path("config/can/can_map.yaml"));
  const std::string base = "virtual:robot_bus_cmd_" + std::to_string(getpid()) + "?bitrate=0";
  std::vector<std::unique_ptr<can::CanBus>> owned, listen;
  std::vector<can::CanBus*> raw;
  for (int b = 0; b < static_cast<int>(map.buses.size()); ++b) {
    owned.push_back(can::open_can_bus(protocol::bus_uri(base, map, b)));
    raw.push_back(owned.back().get());
    listen.push_back(can::open_can_bus(protocol::bus_uri(base, map, b)));
  }
  RobotBus bus(map, raw, RobotBusSettings{});
  const double cases[] = {kNaN, kInf, -kInf, 1e9, -1e9, 1.5, -0.25};
  for (const double v : cases) {
    controller::ActuatorCommand a;
    for (int j = 0; j < 8; ++j) a.spool[j] = j % 2 ? v : -v;
    a.tau_des_Nm.setConstant(v);
    a.ankle_tau_Nm = {v, v};
    const std::uint64_t nonfinite0 = bus.counters().nonfinite_commands;
    bus.send_commands(a, protocol::cia408::kCtlActive, protocol::cia408::kCtlActive);
    // Both legs' commands arrive, every spool in [-1, 1]: NaN / inf as 0, the rest saturated.
    for (std::size_t l = 0; l < map.legs.size(); ++l) {
      can::CanFrame f;
      protocol::LegCommand m;
      bool got = false;
      while (!got && listen[map.legs[l].bus]->receive(f, 2'000'000'000) == can::CanStatus::kOk)
        got = protocol::decode(f, map.legs[l].group_id, m) == protocol::CodecError::kOk;
      ASSERT_TRUE(got) << "leg " << l << ": no valid LEG_CMD for spool " << v;
      for (int s = 0; s < 4; ++s) {
        const double sp = m.valve[s].spool_setpoint;
        EXPECT_GE(sp, -1.0) << v;
        EXPECT_LE(sp, 1.0) << v;
        if (!std::isfinite(v)) EXPECT_EQ(sp, 0.0) << "a non-finite set-point must centre the spool";
        else EXPECT_NEAR(std::abs(sp), std::min(std::abs(v), 1.0), 1.0 / 32767) << v;
      }
    }
    if (!std::isfinite(v)) EXPECT_EQ(bus.counters().nonfinite_commands - nonfinite0, 8u + 8u + 2u) << "spool, torque, foot";
    else EXPECT_EQ(bus.counters().nonfinite_commands, nonfinite0);
  }
}

}  // namespace
}  // namespace strider::drivers
