#!/usr/bin/env bash
# Each fault hil-ecu injects is detected and counted by hil-sim, and a silent torque
# command is put into timeout within its timeout (3 cycle times = 30 ms) plus one
# cycle, measured in hil-sim's own ticks (SIM_Status.TickCounter).
source "$(dirname "$0")/common.sh"
start_sim 30
"$hil_ecu" --config config/hil.yaml --interface "$iface" --mode speed --target-speed-mps 5 \
  --duration 10 --summary-json "$out/hil-ecu.json" \
  --fault 'wrong-crc frames=3 at=2000' \
  --fault 'stuck-counter frames=3 at=3000' \
  --fault 'skip-counter steps=5 at=4000' \
  --fault 'wrong-dlc dlc=4 frames=2 at=5000' \
  --fault 'unknown-ids count=20 id=0x600 at=6000' \
  --fault 'silence ms=300 at=7000'
stop_sim
python3 - "$out/hil-ecu.json" "$out/hil-sim.log" <<'PY'
import json, re, sys
ecu = json.load(open(sys.argv[1]))
log = open(sys.argv[2]).read()
m = re.search(r"rejected: (\d+) \(unknown id (\d+), wrong length (\d+), checksum (\d+), "
              r"counter (\d+)", log)
assert m, "no 'rejected:' line in hil-sim's final statistics"
total, unknown, length, checksum, counter = map(int, m.groups())
t = re.search(r"timeouts: (\d+)", log)
timeouts = int(t.group(1))
dropped = int(re.search(r"rx dropped by kernel (\d+)", log).group(1))
print(f"hil-sim: checksum {checksum}, counter {counter}, wrong length {length}, "
      f"unknown id {unknown}, timeouts {timeouts}; hil-ecu injected {ecu['faults']}")
f = ecu["faults"]
if dropped > 0:
    # hil-sim stalled so long that its socket overflowed: the faulty frames may be among
    # the dropped ones, so exact counts cannot be judged. Said loudly, not passed.
    print(f"SKIPPED: machine too loaded to judge: hil-sim's receive queue overflowed "
          f"({dropped} frames dropped by the kernel, counted)")
    sys.exit(77)
assert f["wrong-crc"] == 3 and f["stuck-counter"] == 3 and f["skip-counter"] == 1
assert f["wrong-dlc"] == 2 and f["unknown-ids"] == 20
assert checksum == 3, "each corrupted checksum rejected once"
assert counter == 3 + 1, "three repeated counters and one jump"
assert length == 2, "each short frame rejected"
assert timeouts >= 1, "the silence put no input into timeout"
# hil-sim receives only the ids it reads (kernel filters): unknown ids never reach it,
# which is the safe reaction; if they do reach it, each must be counted.
assert unknown in (0, 20), f"unknown ids half counted: {unknown}"
s = ecu["silences"]
assert len(s) == 1 and s[0]["reaction_ticks"] >= 0, "timeout never reported on SIM_Status"
period_ticks = 10  # ECU_TorqueCmd cycle 10 ms at hil-sim's 1 ms period
timeout_ticks = 30
print(f"silence: timeout reported {s[0]['reaction_ticks']} ticks after the last accepted frame, "
      f"recovered: {s[0]['recovered']}")
assert 0 < s[0]["reaction_ticks"] <= timeout_ticks + period_ticks
assert s[0]["recovered"], "the input did not come back after the silence"
print("OK: every fault detected and counted, silence reacted in time")
PY
