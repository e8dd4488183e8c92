// Round trip of every frame kind: random values drawn inside each field's range must
// come back within half a quantisation step (scale / 2), and encode/decode must not allocate.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "drivers/protocol/codecs.h"
#include "drivers/protocol/field_codec.h"
#include "tests/support/alloc_counter.h"

namespace strider::protocol {
namespace {

constexpr int kTrials = 2000;

// Uniform physical value inside the field's representable range.
double draw(const FieldSpec& f, std::mt19937_64& rng) {
  const RawRange r = raw_range(f);
  std::uniform_real_distribution<double> u(static_cast<double>(r.min) * f.scale + f.offset,
                                           static_cast<double>(r.max) * f.scale + f.offset);
  return u(rng);
}
uint8_t draw_counter(std::mt19937_64& rng) {
  return static_cast<uint8_t>(std::uniform_int_distribution<int>(kCounterMin, kCounterMax)(rng));
}
uint16_t draw_u16(std::mt19937_64& rng) { return static_cast<uint16_t>(std::uniform_int_distribution<int>(0, 65535)(rng)); }
const FieldSpec& field(FrameKind k, int i) { return frame_spec(k).fields[i]; }
// Rounding to nearest integer raw value: |error| <= scale / 2 (plus double rounding noise).
double tol(FrameKind k, int i) { return field(k, i).scale * 0.5 * (1 + 1e-9); }

TEST(CodecRoundTrip, ValveFeedback) {
  std::mt19937_64 rng(1);
  const auto K = FrameKind::kValveFeedback;
  for (int t = 0; t < kTrials; ++t) {
    ValveFeedback in;
    in.pos_rad = draw(field(K, valve_field::kPos), rng);
    in.vel_radps = draw(field(K, valve_field::kVel), rng);
    in.p_A_Pa = draw(field(K, valve_field::kPressureA), rng);
    in.p_B_Pa = draw(field(K, valve_field::kPressureB), rng);
    in.spool_actual = draw(field(K, valve_field::kSpoolActual), rng);
    in.status_word = draw_u16(rng);
    in.counter = draw_counter(rng);
    can::CanFrame f;
    ASSERT_EQ(encode(in, 0x12, f), CodecError::kOk);
    EXPECT_EQ(f.id(), 0x192u);
    ValveFeedback out;
    ASSERT_EQ(decode(f, 0x12, out), CodecError::kOk);
    EXPECT_NEAR(out.pos_rad, in.pos_rad, tol(K, valve_field::kPos));
    EXPECT_NEAR(out.vel_radps, in.vel_radps, tol(K, valve_field::kVel));
    EXPECT_NEAR(out.p_A_Pa, in.p_A_Pa, tol(K, valve_field::kPressureA));
    EXPECT_NEAR(out.p_B_Pa, in.p_B_Pa, tol(K, valve_field::kPressureB));
    EXPECT_NEAR(out.spool_actual, in.spool_actual, tol(K, valve_field::kSpoolActual));
    EXPECT_EQ(out.status_word, in.status_word);
    EXPECT_EQ(out.counter, in.counter);
  }
}

TEST(CodecRoundTrip, FootFeedback) {
  std::mt19937_64 rng(2);
  const auto K = FrameKind::kFootFeedback;
  for (int t = 0; t < kTrials; ++t) {
    FootFeedback in;
    in.pos_rad = draw(field(K, foot_field::kPos), rng);
    in.vel_radps = draw(field(K, foot_field::kVel), rng);
    in.tau_Nm = draw(field(K, foot_field::kTau), rng);
    in.status_word = draw_u16(rng);
    in.counter = draw_counter(rng);
    can::CanFrame f;
    ASSERT_EQ(encode(in, 0x15, f), CodecError::kOk);
    FootFeedback out;
    ASSERT_EQ(decode(f, 0x15, out), CodecError::kOk);
    EXPECT_NEAR(out.pos_rad, in.pos_rad, tol(K, foot_field::kPos));
    EXPECT_NEAR(out.vel_radps, in.vel_radps, tol(K, foot_field::kVel));
    EXPECT_NEAR(out.tau_Nm, in.tau_Nm, tol(K, foot_field::kTau));
    EXPECT_EQ(out.status_word, in.status_word);
    EXPECT_EQ(out.counter, in.counter);
  }
}

TEST(CodecRoundTrip, ImuFeedback) {
  std::mt19937_64 rng(3);
  const auto K = FrameKind::kImuFeedback;
  std::normal_distribution<double> n(0.0, 1.0);
  for (int t = 0; t < kTrials; ++t) {
    ImuFeedback in;
    double norm = 0;
    for (double& q : in.q_WI_wxyz) {
      q = n(rng);
      norm += q * q;
    }
    for (double& q : in.q_WI_wxyz) q /= std::sqrt(norm);
    for (int i = 0; i < 3; ++i) in.w_WI_I_radps[i] = draw(field(K, imu_field::kWx + i), rng);
    for (int i = 0; i < 3; ++i) in.a_I_mps2[i] = draw(field(K, imu_field::kAx + i), rng);
    in.status_word = draw_u16(rng);
    in.counter = draw_counter(rng);
    can::CanFrame f;
    ASSERT_EQ(encode(in, 0x31, f), CodecError::kOk);
    ImuFeedback out;
    ASSERT_EQ(decode(f, 0x31, out), CodecError::kOk);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(out.q_WI_wxyz[i], in.q_WI_wxyz[i], tol(K, imu_field::kQw + i));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(out.w_WI_I_radps[i], in.w_WI_I_radps[i], tol(K, imu_field::kWx + i));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(out.a_I_mps2[i], in.a_I_mps2[i], tol(K, imu_field::kAx + i));
    EXPECT_EQ(out.status_word, in.status_word);
    EXPECT_EQ(out.counter, in.counter);
  }
}

TEST(CodecRoundTrip, LegCommand) {
  std::mt19937_64 rng(4);
  const auto K = FrameKind::kLegCommand;
  for (int t = 0; t < kTrials; ++t) {
    LegCommand in;
    for (int j = 0; j < kValvesPerLeg; ++j) {
      in.valve[j].spool_setpoint = draw(field(K, j * leg_field::kSlotStride + leg_field::kSpool), rng);
      in.valve[j].tau_des_Nm = draw(field(K, j * leg_field::kSlotStride + leg_field::kTau), rng);
      in.valve[j].control_word = draw_u16(rng);
    }
    in.foot.tau_cmd_Nm = draw(field(K, leg_field::kFootTau), rng);
    in.foot.control_word = draw_u16(rng);
    in.counter = draw_counter(rng);
    can::CanFrame f;
    ASSERT_EQ(encode(in, 0x10, f), CodecError::kOk);
    EXPECT_EQ(f.id(), 0x210u);
    EXPECT_TRUE(f.fd);
    LegCommand out;
    ASSERT_EQ(decode(f, 0x10, out), CodecError::kOk);
    for (int j = 0; j < kValvesPerLeg; ++j) {
      EXPECT_NEAR(out.valve[j].spool_setpoint, in.valve[j].spool_setpoint, tol(K, j * 3 + leg_field::kSpool));
      EXPECT_NEAR(out.valve[j].tau_des_Nm, in.valve[j].tau_des_Nm, tol(K, j * 3 + leg_field::kTau));
      EXPECT_EQ(out.valve[j].control_word, in.valve[j].control_word);
    }
    EXPECT_NEAR(out.foot.tau_cmd_Nm, in.foot.tau_cmd_Nm, tol(K, leg_field::kFootTau));
    EXPECT_EQ(out.foot.control_word, in.foot.control_word);
    EXPECT_EQ(out.counter, in.counter);
  }
}

TEST(CodecRoundTrip, SyncNmtHeartbeatEmcy) {
  for (int c = kCounterMin; c <= kCounterMax; ++c) {
    can::CanFrame f;
    ASSERT_EQ(encode(SyncMsg{static_cast<uint8_t>(c)}, f), CodecError::kOk);
    EXPECT_EQ(f.id(), 0x080u);
    EXPECT_FALSE(f.fd);
    SyncMsg s;
    ASSERT_EQ(decode(f, s), CodecError::kOk);
    EXPECT_EQ(s.counter, c);
  }
  for (NmtCommandCode cmd : {NmtCommandCode::kStart, NmtCommandCode::kStop, NmtCommandCode::kEnterPreOperational,
                             NmtCommandCode::kResetNode, NmtCommandCode::kResetCommunication}) {
    can::CanFrame f;
    ASSERT_EQ(encode(NmtMsg{cmd, 0x21}, f), CodecError::kOk);
    NmtMsg m;
    ASSERT_EQ(decode(f, m), CodecError::kOk);
    EXPECT_EQ(m.command, cmd);
    EXPECT_EQ(m.node_id, 0x21);
  }
  for (NmtState st : {NmtState::kBootUp, NmtState::kStopped, NmtState::kOperational, NmtState::kPreOperational}) {
    can::CanFrame f;
    ASSERT_EQ(encode(HeartbeatMsg{st}, 0x01, f), CodecError::kOk);
    EXPECT_EQ(f.id(), 0x701u);
    HeartbeatMsg h;
    ASSERT_EQ(decode(f, 0x01, h), CodecError::kOk);
    EXPECT_EQ(h.state, st);
  }
  can::CanFrame f;
  ASSERT_EQ(encode(EmcyMsg{0x8130, 0x11, 7}, 0x13, f), CodecError::kOk);
  EXPECT_EQ(f.id(), 0x093u);
  EmcyMsg e;
  ASSERT_EQ(decode(f, 0x13, e), CodecError::kOk);
  EXPECT_EQ(e.error_code, 0x8130);
  EXPECT_EQ(e.error_register, 0x11);
  EXPECT_EQ(e.fault_code, 7);
}

TEST(CodecRoundTrip, EncodeDecodeDoNotAllocate) {
  ValveFeedback vf;
  ImuFeedback imu;
  LegCommand cmd;
  RollingCounter rc;
  can::CanFrame f;
  test::AllocationGuard guard;
  for (int i = 0; i < 100; ++i) {
    vf.counter = static_cast<uint8_t>(1 + i);
    encode(vf, 0x11, f);
    decode(f, 0x11, vf, &rc);
    encode(imu, 0x31, f);
    decode(f, 0x31, imu);
    encode(cmd, 0x10, f);
    decode(f, 0x10, cmd);
  }
  EXPECT_EQ(guard.count(), 0u);
}

}  // namespace
}  // namespace strider::protocol
