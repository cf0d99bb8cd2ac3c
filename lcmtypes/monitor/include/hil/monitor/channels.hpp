#pragma once
// LCM channel names and the default URL of the simulator's monitoring.
#include <string_view>

namespace hil::monitor {

// ttl=0: multicast stays on this host unless the user asks for more.
inline constexpr std::string_view kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

inline constexpr std::string_view kStateChannel = "HIL_STATE";      // hil_state_t
inline constexpr std::string_view kStatsChannel = "HIL_STATS";      // hil_stats_t
inline constexpr std::string_view kCanChannel = "HIL_CAN";          // hil_can_frame_t
inline constexpr std::string_view kCommandChannel = "HIL_COMMAND";  // hil_command_t

}  // namespace hil::monitor
