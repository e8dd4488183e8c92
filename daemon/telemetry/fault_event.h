#pragma once
// FaultEventMsg: one fault transition as carried on DDS "strider/faults"
// (IDL strider_msgs::FaultEvent). Plain fixed-size data, no DDS types.
#include <cstdint>

namespace strider::dds {

/// A fault raised or cleared by a daemon component.
struct FaultEventMsg {
  double t_s = 0.0;          ///< daemon time of the transition, s
  char source[32] = {};      ///< raising component, NUL-terminated, at most 31 chars
  std::uint32_t code = 0;    ///< component-specific fault code
  bool active = false;       ///< true: raised, false: cleared
  char text[128] = {};       ///< detail, NUL-terminated, at most 127 chars
};

}  // namespace strider::dds
