// Every named codec error: each bad frame is rejected with its own error, leaves the output
// untouched and is counted; encoders saturate out-of-range values and refuse NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "drivers/protocol/codecs.h"
#include "drivers/protocol/field_codec.h"

namespace strider::protocol {
namespace {

can::CanFrame valve_frame(uint8_t node, uint8_t counter = 7) {
  ValveFeedback v;
  v.pos_rad = 0.5;
  v.p_A_Pa = 10e6;
  v.p_B_Pa = 5e6;
  v.counter = counter;
  can::CanFrame f;
  EXPECT_EQ(encode(v, node, f), CodecError::kOk);
  return f;
}
void put_raw(can::CanFrame& f, FrameKind k, int field, uint64_t raw) {
  const FieldSpec& s = frame_spec(k).fields[field];
  const int n = s.type == FieldType::kU8 ? 1 : (s.type == FieldType::kU16 || s.type == FieldType::kI16) ? 2 : 4;
  for (int i = 0; i < n; ++i) f.raw.data[s.byte_offset + i] = static_cast<uint8_t>(raw >> (8 * i));
}
// Decodes f as valve feedback of node 0x11 into a sentinel; the sentinel must survive an error.
CodecError decode_valve(const can::CanFrame& f, RollingCounter* rc = nullptr) {
  ValveFeedback out;
  out.pos_rad = 99.0;
  const CodecError e = decode(f, 0x11, out, rc);
  if (e != CodecError::kOk) {
    EXPECT_EQ(out.pos_rad, 99.0) << "output written on " << to_string(e);
  }
  return e;
}

TEST(CodecBadFrame, WrongDlc) {
  can::CanFrame f = valve_frame(0x11);
  f.raw.len = 12;
  EXPECT_EQ(decode_valve(f), CodecError::kWrongDlc);
  f.raw.len = 20;
  EXPECT_EQ(decode_valve(f), CodecError::kWrongDlc);
  can::CanFrame s;
  encode(SyncMsg{3}, s);
  s.raw.len = 0;
  SyncMsg m;
  EXPECT_EQ(decode(s, m), CodecError::kWrongDlc);
}

TEST(CodecBadFrame, WrongFormat) {
  can::CanFrame f = valve_frame(0x11);
  f.fd = false;  // the feedback PDO is a CAN FD frame
  EXPECT_EQ(decode_valve(f), CodecError::kWrongFormat);
  f = valve_frame(0x11);
  f.raw.can_id |= CAN_EFF_FLAG;
  EXPECT_EQ(decode_valve(f), CodecError::kWrongFormat);
  f = valve_frame(0x11);
  f.raw.can_id |= CAN_RTR_FLAG;
  EXPECT_EQ(decode_valve(f), CodecError::kWrongFormat);
  f = valve_frame(0x11);
  f.raw.can_id = CAN_ERR_FLAG | 0x191;
  EXPECT_EQ(decode_valve(f), CodecError::kWrongFormat);
}

TEST(CodecBadFrame, WrongIdAndWrongNode) {
  can::CanFrame s;
  encode(SyncMsg{3}, s);
  EXPECT_EQ(decode_valve(s), CodecError::kWrongId);
  EXPECT_EQ(decode_valve(valve_frame(0x12)), CodecError::kWrongNode);
  can::CanFrame hb;
  encode(HeartbeatMsg{NmtState::kOperational}, 0x21, hb);
  HeartbeatMsg h;
  EXPECT_EQ(decode(hb, 0x22, h), CodecError::kWrongNode);
  EXPECT_EQ(decode(hb, 0x21, h), CodecError::kOk);
  LegCommand c;
  can::CanFrame cf;
  encode(c, 0x10, cf);
  EXPECT_EQ(decode(cf, 0x20, c), CodecError::kWrongNode);
}

TEST(CodecBadFrame, OutOfRangeFieldsAreRejected) {
  const auto K = FrameKind::kValveFeedback;
  can::CanFrame f = valve_frame(0x11);
  put_raw(f, K, valve_field::kPos, 0x7FFFFFFFu);  // 2147 rad: not a joint angle
  EXPECT_EQ(decode_valve(f), CodecError::kOutOfRange);
  f = valve_frame(0x11);
  put_raw(f, K, valve_field::kPressureA, 0xFFFF);  // 32.67 MPa > 32 MPa sensor range
  EXPECT_EQ(decode_valve(f), CodecError::kOutOfRange);
  f = valve_frame(0x11);
  put_raw(f, K, valve_field::kSpoolActual, 0x8000);  // -32768 / 32767 < -1
  EXPECT_EQ(decode_valve(f), CodecError::kOutOfRange);
  for (uint64_t c : {0u, 241u, 255u}) {
    f = valve_frame(0x11);
    put_raw(f, K, valve_field::kCounter, c);
    EXPECT_EQ(decode_valve(f), CodecError::kOutOfRange) << c;
  }
  can::CanFrame n;
  encode(NmtMsg{NmtCommandCode::kStart, 0}, n);
  n.raw.data[0] = 0x03;  // no such NMT command
  NmtMsg nm;
  EXPECT_EQ(decode(n, nm), CodecError::kOutOfRange);
  can::CanFrame hb;
  encode(HeartbeatMsg{NmtState::kOperational}, 0x11, hb);
  hb.raw.data[0] = 0x06;  // no such NMT state
  HeartbeatMsg h;
  EXPECT_EQ(decode(hb, 0x11, h), CodecError::kOutOfRange);
}

TEST(CodecBadFrame, NonUnitQuaternion) {
  ImuFeedback imu;
  imu.q_WI_wxyz = {0.5, 0.0, 0.0, 0.0};
  can::CanFrame f;
  ASSERT_EQ(encode(imu, 0x31, f), CodecError::kOk);
  ImuFeedback out;
  EXPECT_EQ(decode(f, 0x31, out), CodecError::kBadQuaternion);
  imu.q_WI_wxyz = {0.0, 0.0, 0.0, 0.0};
  encode(imu, 0x31, f);
  EXPECT_EQ(decode(f, 0x31, out), CodecError::kBadQuaternion);
}

TEST(CodecBadFrame, RepeatedAndStaleCounters) {
  RollingCounter rc;
  EXPECT_EQ(decode_valve(valve_frame(0x11, 5), &rc), CodecError::kOk);
  EXPECT_EQ(decode_valve(valve_frame(0x11, 5), &rc), CodecError::kRepeatedCounter);
  EXPECT_EQ(decode_valve(valve_frame(0x11, 4), &rc), CodecError::kStaleCounter);
  EXPECT_EQ(decode_valve(valve_frame(0x11, 6), &rc), CodecError::kOk);
  EXPECT_EQ(decode_valve(valve_frame(0x11, 6 + 121), &rc), CodecError::kStaleCounter);  // > half range ahead = behind
  EXPECT_EQ(decode_valve(valve_frame(0x11, 9), &rc), CodecError::kOk);
  EXPECT_EQ(rc.skipped(), 2u);  // 7 and 8 never arrived
  // Wrap-around: 240 is followed by 1.
  RollingCounter w;
  EXPECT_EQ(w.accept(239), CodecError::kOk);
  EXPECT_EQ(w.accept(240), CodecError::kOk);
  EXPECT_EQ(w.accept(1), CodecError::kOk);
  EXPECT_EQ(w.accept(240), CodecError::kStaleCounter);
  // Lockstep: feedback must answer the current SYNC.
  RollingCounter e;
  EXPECT_EQ(e.accept_expected(10, 10), CodecError::kOk);
  EXPECT_EQ(e.accept_expected(10, 11), CodecError::kRepeatedCounter);
  EXPECT_EQ(e.accept_expected(9, 11), CodecError::kStaleCounter);
  EXPECT_EQ(e.accept_expected(11, 11), CodecError::kOk);
  // A frame rejected for another reason does not advance the counter.
  RollingCounter r2;
  can::CanFrame bad = valve_frame(0x11, 20);
  bad.raw.len = 12;
  EXPECT_EQ(decode_valve(bad, &r2), CodecError::kWrongDlc);
  EXPECT_FALSE(r2.has_last());
}

TEST(CodecBadFrame, EncodeSaturatesAndRefusesNaN) {
  ValveFeedback v;
  v.pos_rad = 10.0;
  v.p_A_Pa = -5e6;
  can::CanFrame f;
  EXPECT_EQ(encode(v, 0x11, f), CodecError::kOutOfRange);
  ValveFeedback out;
  ASSERT_EQ(decode(f, 0x11, out), CodecError::kOk);  // saturated values are inside the range
  EXPECT_NEAR(out.pos_rad, M_PI, 1e-6);
  EXPECT_NEAR(out.p_A_Pa, -1e5, 500.0);
  v = ValveFeedback{};
  v.vel_radps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(encode(v, 0x11, f), CodecError::kNotFinite);
  LegCommand c;
  c.valve[2].tau_des_Nm = std::numeric_limits<double>::infinity();
  EXPECT_EQ(encode(c, 0x10, f), CodecError::kNotFinite);
}

TEST(CodecBadFrame, ErrorsAreCountedByName) {
  CodecErrorCounts counts;
  can::CanFrame f = valve_frame(0x11);
  f.raw.len = 12;
  counts.count(decode_valve(f));
  counts.count(decode_valve(valve_frame(0x12)));
  counts.count(decode_valve(valve_frame(0x11)));
  EXPECT_EQ(counts[CodecError::kWrongDlc], 1u);
  EXPECT_EQ(counts[CodecError::kWrongNode], 1u);
  EXPECT_EQ(counts[CodecError::kOk], 1u);
  EXPECT_EQ(counts.errors(), 2u);
  for (int i = 0; i < kCodecErrorCount; ++i) EXPECT_STRNE(to_string(static_cast<CodecError>(i)), "unknown");
}

}  // namespace
}  // namespace strider::protocol
