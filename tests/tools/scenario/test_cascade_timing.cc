// CascadeController's hand-offs between the rate groups (cascade_controller.h, docs/controller.md
// "Latency chain"), checked tick by tick on a live plant: the servo of tick k runs on the
// TorqueCommand delivered before tick k (a second ServoStage fed that command gives the same
// spools, bit for bit), THOC waits for the first plan and then runs every thoc_divider ticks, and
// each release's output is what the next tick's consumer reads.
#include <gtest/gtest.h>

#include "control/controller/cascade_controller.h"
#include "control/robot/load_robot_config.h"
#include "sim_plant/plant/plant_sim.h"
#include "tests/support/test_paths.h"
#include "tools/scenario/sil_run.h"

namespace strider::scenario {
namespace {

struct Loop {
  robot::RobotConfig robot = robot::load_robot_config(test::source_path("config/robot/strider.yaml"));
  model::Model model = controller::load_controller_model(robot);
  controller::ControllerSettings settings;
  plant::PlantSim sim;
  controller::SensorFrame frame;
  controller::MotionCommand cmd;
  plant::ActuatorCommands pc;
  Loop() {
    sim.configure(robot, plant::PlantOptions{});
    sim.reset();
    to_frame(sim.sensors(), frame);
  }
};

TEST(CascadeTiming, StagesHandOffLikeStriderdsRateGroups) {
  Loop x;
  const controller::CascadeTiming timing;  // the defaults: striderd's chain
  ASSERT_TRUE(timing.torque_at_next_tick && timing.plan_at_next_release && timing.command_delay_ticks == 1);
  controller::CascadeController ctrl(x.model, x.robot, x.settings, timing);
  controller::ServoStage servo(x.robot, x.settings, timing.command_delay_ticks);  // the servo thread's stage
  ctrl.reset(x.frame, 0.75);
  servo.reset();
  const int thoc = x.settings.thoc_divider, mpc = x.settings.mpc_divider;
  ASSERT_EQ(mpc % thoc, 0);
  for (int k = 0; k < 3 * mpc + 1; ++k) {
    to_frame(x.sim.sensors(), x.frame);
    const controller::TorqueCommand delivered = ctrl.delivered_torque();
    const long mpc_runs = ctrl.mpc_runs(), thoc_runs = ctrl.thoc_runs();
    ASSERT_EQ(ctrl.ticks(), k);
    const controller::ActuatorCommand a = ctrl.tick(x.frame, x.cmd);
    // Servo: the torque delivered before this tick (none before THOC's first release).
    EXPECT_EQ(a.spool, servo.update(delivered, x.frame, ctrl.estimate(), x.settings.servo_period_s).spool) << k;
    if (k <= thoc) {
      EXPECT_FALSE(delivered.valid) << k;
    }
    // MPC from tick 0 every mpc ticks; its plan reaches the next THOC release (tick k + thoc).
    const bool mpc_ran = ctrl.mpc_runs() > mpc_runs;
    EXPECT_EQ(mpc_ran, k % mpc == 0) << k;
    if (mpc_ran) {
      EXPECT_EQ(ctrl.delivered_plan().t_s, x.frame.t_s) << k;
    }
    // THOC every thoc ticks once a plan was delivered (tick 0's, so from tick thoc on); its
    // torques reach the servo of the next tick.
    const bool thoc_ran = ctrl.thoc_runs() > thoc_runs;
    EXPECT_EQ(thoc_ran, k % thoc == 0 && k >= thoc) << k;
    EXPECT_EQ(ctrl.delivered_torque().t_s, thoc_ran ? x.frame.t_s : delivered.t_s) << k;
    if (thoc_ran) {
      EXPECT_TRUE(ctrl.delivered_torque().valid) << k;
    }
    to_plant(a, x.pc);
    x.sim.step(x.pc);
  }
}

// same_tick(): every output used in the tick that computed it, measured pressures (the earlier
// zero-computation-time sequence).
TEST(CascadeTiming, SameTickUsesEachOutputInItsOwnTick) {
  Loop x;
  const controller::CascadeTiming timing = controller::CascadeTiming::same_tick();
  controller::CascadeController ctrl(x.model, x.robot, x.settings, timing);
  controller::ServoStage servo(x.robot, x.settings, 0);
  ctrl.reset(x.frame, 0.75);
  servo.reset();
  for (int k = 0; k < 2 * x.settings.mpc_divider + 1; ++k) {
    to_frame(x.sim.sensors(), x.frame);
    const long thoc_runs = ctrl.thoc_runs();
    const controller::ActuatorCommand a = ctrl.tick(x.frame, x.cmd);
    EXPECT_EQ(ctrl.thoc_runs() > thoc_runs, k % x.settings.thoc_divider == 0) << k;
    EXPECT_EQ(a.spool, servo.update(ctrl.torque(), x.frame, ctrl.estimate(), x.settings.servo_period_s).spool) << k;
    if (k % x.settings.mpc_divider == 0) {
      EXPECT_EQ(ctrl.delivered_plan().t_s, x.frame.t_s) << k;
    }
    to_plant(a, x.pc);
    x.sim.step(x.pc);
  }
}

}  // namespace
}  // namespace strider::scenario
