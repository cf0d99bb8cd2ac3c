#!/usr/bin/env bash
# The rig's faults end to end, one after the other under hil-ecu's closed speed loop:
# the interface down and up, deleted and re-added, hil-sim stopped for 1 s (SIGSTOP),
# a burst of foreign frames at wire rate and a burst of the ECU's own torque ID with
# a stale payload, a flood of malformed HIL_COMMAND datagrams and commands with a
# wrong key or none, then SIGTERM mid-traffic. hil-sim must survive each, count it,
# apply no command, and print its final statistics on SIGTERM with exit status 0.
source "$(dirname "$0")/common.sh"
ip link set lo up 2>/dev/null || true
ip route show 224.0.0.0/4 2>/dev/null | grep -q . || ip route add 224.0.0.0/4 dev lo 2>/dev/null || true
(umask 077 && head -c 32 /dev/urandom >"$out/command.key" && head -c 32 /dev/urandom >"$out/wrong.key")
"$hil_sim" --config config/hil.yaml --interface "$iface" --duration 60 --priority 0 \
  --lcm-url "$lcm_url" --accept-commands --command-key-file "$out/command.key" \
  >"$out/hil-sim.log" 2>&1 &
sim_pid=$!
started+=("$sim_pid")
sleep 1
kill -0 "$sim_pid" 2>/dev/null || { cat "$out/hil-sim.log"; echo "FAIL: hil-sim did not start"; exit 1; }
"$hil_ecu" --config config/hil.yaml --interface "$iface" --mode speed --target-speed-mps 10 \
  --duration 24 --summary-json "$out/hil-ecu.json" >"$out/hil-ecu.log" 2>&1 &
ecu_pid=$!
started+=("$ecu_pid")
events=()
event() { events+=("$(date +%s.%N) $*"); echo "fault matrix: $*"; }
sleep 4
event "interface down for 1 s"
ip link set "$iface" down; sleep 1; ip link set "$iface" up
sleep 3
event "interface deleted for 1 s and re-added"
ip link delete "$iface"; sleep 1
ip link add dev "$iface" type vcan; ip link set "$iface" up
sleep 3
event "hil-sim stopped for 1 s"
kill -STOP "$sim_pid"; sleep 1; kill -CONT "$sim_pid"
sleep 3
burst=2000
event "burst of $burst foreign frames (0x600) at wire rate"
cangen "$iface" -I 600 -L 8 -D i -g 0 -n "$burst" || true
sleep 1
event "burst of $burst stale ECU_TorqueCmd frames (all-zero payload) at wire rate"
cangen "$iface" -I 100 -L 8 -D 0000000000000000 -g 0 -n "$burst" || true
sleep 1
flood=1000
event "flood of $flood malformed HIL_COMMAND datagrams, a PAUSE with a wrong key, one unsigned"
python3 - "$lcm_url" "$flood" <<'PY'
import random, re, socket, struct, sys
group, port = re.match(r"udpm://([\d.]+):(\d+)", sys.argv[1]).groups()
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
rng = random.Random(7)
for seq in range(int(sys.argv[2])):  # LCM's short-message header, then garbage
    payload = bytes(rng.getrandbits(8) for _ in range(rng.randint(0, 120)))
    s.sendto(struct.pack(">II", 0x4C433032, seq) + b"HIL_COMMAND\0" + payload,
             (group, int(port)))
PY
"$hil_command" --lcm-url "$lcm_url" --key-file "$out/wrong.key" pause || true
"$hil_command" --lcm-url "$lcm_url" pause || true
sleep 2
alive_before_term=0
kill -0 "$sim_pid" 2>/dev/null && alive_before_term=1
event "SIGTERM to hil-sim mid-traffic"
kill -TERM "$sim_pid"
sim_status=0
wait "$sim_pid" || sim_status=$?
wait "$ecu_pid" || true
cat "$out/hil-sim.log"
tail -n 12 "$out/hil-ecu.log"
python3 - "$out/hil-sim.log" "$out/hil-ecu.json" "$sim_status" "$alive_before_term" "$burst" \
  "$flood" <<'PY'
import json, re, sys
import verdict
text = open(sys.argv[1]).read()
ecu = json.load(open(sys.argv[2]))
status, alive, burst = int(sys.argv[3]), sys.argv[4] == "1", int(sys.argv[5])
flood = int(sys.argv[6])
commands = re.search(r"received (\d+), rejected (\d+) \(disabled (\d+), invalid (\d+), "
                     r"unsigned (\d+), bad tag (\d+)", text)
received, rejected, _, invalid, unsigned, bad_tag = map(int, commands.groups())
applied = int(re.search(r"by the loop: applied (\d+)", text).group(1))
print(f"commands: received {received}, rejected {rejected} (invalid {invalid}, unsigned "
      f"{unsigned}, bad tag {bad_tag}), applied by the loop {applied}")
stats = verdict.sim_stats(sys.argv[1])
reconnects = int(re.search(r"reconnects (\d+)", text).group(1))
checksum = stats["rejected_by"]["checksum"]
dropped = stats["rx_dropped"]
print(f"hil-sim exit {status}, reconnects {reconnects}, misses {stats['misses']}, "
      f"rejected {stats['rejected_by']}, kernel drops {dropped}")
# The all-zero torque frames: CRC-8 SAE J1850 of seven zero bytes is 0x0A, not 0x00,
# so each is a checksum error; the kernel may drop some of a wire-rate burst (counted).
verdict.judge([
    ("hil-sim survived every fault until SIGTERM", alive, False),
    (f"SIGTERM: exit status 0 (got {status})", status == 0, False),
    ("final statistics printed on SIGTERM", "ticks executed" in text, False),
    (f"interface down/up and delete/re-add: reconnects {reconnects} == 2", reconnects == 2, False),
    (f"the 1 s stop counted as missed deadlines: {stats['misses']} >= 900",
     stats["misses"] >= 900, False),
    ("the miss run latched the loop fault", "(fault: yes)" in text, False),
    (f"every stale torque frame rejected or dropped by the kernel: {checksum} + {dropped} "
     f">= {burst}", checksum + dropped >= burst, False),
    (f"nothing else rejected for its checksum: {checksum} <= {burst}", checksum <= burst, False),
    ("foreign ids filtered by the kernel: unknown id 0",
     stats["rejected_by"]["unknown id"] == 0, False),
    ("hil-ecu received SIM_Status", bool(ecu["sim_status_seen"]), False),
    (f"every command received was rejected: {rejected} == {received}", rejected == received,
     False),
    ("no command applied", applied == 0, False),
    (f"the wrong key's PAUSE refused as a bad tag, the unsigned one as unsigned: {bad_tag}, "
     f"{unsigned}", bad_tag == 1 and unsigned == 1, False),
    # Datagrams the socket buffer had no room for never reach hil-sim; the rest are counted.
    (f"malformed datagrams counted as invalid: {invalid} of {flood}, at least half",
     flood // 2 <= invalid <= flood, False),
], None, "every fault survived and counted; SIGTERM printed the statistics and exited 0")
PY
