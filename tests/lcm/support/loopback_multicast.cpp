#include "loopback_multicast.hpp"

#include <sched.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "subprocess.hpp"

namespace hil::test {

std::string isolate_network(MulticastRoute route) {
  if (::geteuid() != 0) {
    return "needs root to create a private network namespace (unshare CLONE_NEWNET)";
  }
  if (::unshare(CLONE_NEWNET) != 0) {
    return std::string("cannot create a network namespace: ") + std::strerror(errno);
  }
  const std::string log = "/dev/null";
  try {
    if (run_command({"ip", "link", "set", "lo", "up"}, log) != 0) {
      return "'ip link set lo up' failed in the test's network namespace";
    }
    if (route == MulticastRoute::kLoopback &&
        run_command({"ip", "route", "add", "224.0.0.0/4", "dev", "lo"}, log) != 0) {
      return "'ip route add 224.0.0.0/4 dev lo' failed in the test's network namespace";
    }
  } catch (const std::exception& e) {
    return std::string("cannot run ip (iproute2): ") + e.what();
  }
  return {};
}

}  // namespace hil::test
