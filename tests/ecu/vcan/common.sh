# Shared by the vcan integration tests: arguments, a private vcan interface, and
# clean-up of what the test started. Sourced; expects $test_name set.
#   <test>.sh HIL_SIM HIL_ECU HIL_LATENCY OUT_DIR
set -euo pipefail
hil_sim=$1 hil_ecu=$2 hil_latency=$3 out=$4
# The scripts' python judges with verdict.py (beside this file).
PYTHONPATH="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)${PYTHONPATH:+:$PYTHONPATH}"
export PYTHONPATH
rm -rf "$out" && mkdir -p "$out"
# One interface per test, so that tests (and other strands' tests) cannot hear each other.
iface=vhil$$
iface=${iface:0:15}
if ! ip link add dev "$iface" type vcan 2>/dev/null; then
  echo "SKIPPED: cannot create a vcan interface here (run inside tests/vm/run-in-vm)"
  exit 77
fi
ip link set "$iface" up
started=()
cleanup() {
  for pid in "${started[@]}"; do kill "$pid" 2>/dev/null || true; done
  ip link delete "$iface" 2>/dev/null || true
}
trap cleanup EXIT
start_sim() {  # start_sim SECONDS [hil-sim options]: hil-sim on our interface, output in $out/hil-sim.log
  # --priority 0: on shared (virtual) machines a SCHED_FIFO 80 loop that cannot keep up
  # starves everything else, this test included. Without other options --no-lcm: the
  # test reads nothing from LCM.
  local seconds=$1
  shift
  [ $# -gt 0 ] || set -- --no-lcm
  "$hil_sim" --config config/hil.yaml --interface "$iface" --duration "$seconds" --priority 0 "$@" \
    >"$out/hil-sim.log" 2>&1 &
  sim_pid=$!
  started+=("$sim_pid")
  sleep 1
  kill -0 "$sim_pid" 2>/dev/null || { cat "$out/hil-sim.log"; echo "FAIL: hil-sim did not start"; exit 1; }
}
stop_sim() {  # SIGINT: hil-sim prints its final statistics
  kill -INT "$sim_pid" 2>/dev/null || true
  wait "$sim_pid" || true
  cat "$out/hil-sim.log"
}
# The model's own state, recorded over LCM: a private group port per test run, on
# loopback (a bare guest needs the multicast route).
lcm_url="udpm://239.255.76.67:$((20000 + $$ % 20000))?ttl=0"
hil_log=$(dirname "$hil_ecu")/../hil-log/hil-log
hil_command=$(dirname "$hil_ecu")/../hil-command/hil-command
start_recording() {  # start_recording FILE.lcm: lcm-logger on $lcm_url
  command -v lcm-logger >/dev/null || { echo "SKIPPED: lcm-logger not installed"; exit 77; }
  ip link set lo up 2>/dev/null || true
  ip route show 224.0.0.0/4 2>/dev/null | grep -q . || ip route add 224.0.0.0/4 dev lo 2>/dev/null || true
  lcm-logger --quiet --lcm-url="$lcm_url" "$1" >"$1.logger.log" 2>&1 &
  logger_pid=$!
  started+=("$logger_pid")
}
stop_recording() {  # stop_recording FILE.lcm FILE.csv FIELDS: HIL_STATE's FIELDS as CSV
  kill -INT "$logger_pid" 2>/dev/null || true
  wait "$logger_pid" || true
  "$hil_log" csv "$1" --output "$2" --fields "$3"
}
