#!/usr/bin/env bash
# Each fault hil-ecu injects is detected and counted by hil-sim, and a silent torque
# command is put into timeout within its timeout (3 cycle times = 30 ms) plus one
# cycle, measured in hil-sim's own ticks (SIM_Status.TickCounter); the safe reaction
# is checked on the model's side (HIL_STATE over LCM): once the torque command is
# older than its timeout plus one loop period, no wheel gets drive torque.
# Corrupt frames are injected one at a time, 100 ms apart: three bad frames in a row
# would leave a 40 ms gap of valid ones, a timeout of its own.
source "$(dirname "$0")/common.sh"
start_recording "$out/run.lcm"
start_sim 30 --lcm-url "$lcm_url"
faults=()
for at in 2000 2100 2200; do faults+=(--fault "wrong-crc frames=1 at=$at"); done
for at in 3000 3100 3200; do faults+=(--fault "stuck-counter frames=1 at=$at"); done
faults+=(--fault 'skip-counter steps=5 at=4000')
for at in 5000 5100; do faults+=(--fault "wrong-dlc dlc=4 frames=1 at=$at"); done
faults+=(--fault 'unknown-ids count=20 id=0x600 at=6000' --fault 'silence ms=300 at=7000')
"$hil_ecu" --config config/hil.yaml --interface "$iface" --mode speed --target-speed-mps 5 \
  --duration 10 --summary-json "$out/hil-ecu.json" "${faults[@]}"
stop_sim
stop_recording "$out/run.lcm" "$out/states.csv" \
  sim_time_s,inputs_timed_out,input_age_ns_0,commanded_drive_torque_Nm_fl,commanded_drive_torque_Nm_fr,commanded_drive_torque_Nm_rl,commanded_drive_torque_Nm_rr
python3 - "$out/hil-ecu.json" "$out/hil-sim.log" "$out/states.csv" <<'PY'
import csv, json, re, sys
import verdict
ecu = json.load(open(sys.argv[1]))
stats = verdict.sim_stats(sys.argv[2])
states = list(csv.DictReader(open(sys.argv[3])))
torque_fields = [f"commanded_drive_torque_Nm_{w}" for w in ("fl", "fr", "rl", "rr")]
timeout_ns, period_ns = 30_000_000, 1_000_000
stale = [r for r in states if int(r["input_age_ns_0"]) > timeout_ns + period_ns]
driven_while_stale = [r for r in stale if any(float(r[f]) != 0.0 for f in torque_fields)]
driving = [r for r in states if float(r["commanded_drive_torque_Nm_rl"]) > 0.0]
print(f"HIL_STATE: {len(states)} states, {len(driving)} with drive torque, {len(stale)} with the "
      f"torque command older than {(timeout_ns + period_ns) // 1_000_000} ms, "
      f"{len(driven_while_stale)} of those with drive torque")
m = re.search(r"rejected: (\d+) \(unknown id (\d+), wrong length (\d+), checksum (\d+), "
              r"counter (\d+)", stats["text"])
assert m, "no 'rejected:' line in hil-sim's final statistics"
total, unknown, length, checksum, counter = map(int, m.groups())
f = ecu["faults"]
print(f"hil-sim: checksum {checksum}, counter {counter}, wrong length {length}, "
      f"unknown id {unknown}, timeouts {stats['timeouts']}; hil-ecu injected {f}")
s = ecu["silences"]
reaction = s[0]["reaction_ticks"] if len(s) == 1 else -1
print(f"silence: timeout reported {reaction} ticks after the last accepted frame, "
      f"recovered: {s[0]['recovered'] if s else None}")
period_ticks = 10  # ECU_TorqueCmd cycle 10 ms at hil-sim's 1 ms period
timeout_ticks = 30
# hil-ecu's own bookkeeping is never excused; hil-sim's exact counts and reaction
# are, when the machine stalled the frames into timeouts of their own (after a
# timeout the receiver takes the next counter as it comes) or overflowed the queue.
verdict.judge([
    ("hil-ecu injected 3 wrong CRCs, 3 stuck counters, 1 jump, 2 short frames, 20 unknown ids",
     f["wrong-crc"] == 3 and f["stuck-counter"] == 3 and f["skip-counter"] == 1
     and f["wrong-dlc"] == 2 and f["unknown-ids"] == 20, False),
    (f"each corrupted checksum rejected once: {checksum} == 3", checksum == 3, True),
    (f"three repeated counters and one jump rejected: {counter} == 4", counter == 3 + 1, True),
    (f"each short frame rejected: {length} == 2", length == 2, True),
    # hil-sim receives only the ids it reads (kernel filters): unknown ids never reach
    # it, which is the safe reaction; if they do reach it, each must be counted.
    (f"unknown ids filtered or all counted: {unknown} in (0, 20)", unknown in (0, 20), False),
    ("the silence put the torque command into timeout", stats["timeouts"] >= 1, False),
    (f"timeout on SIM_Status {reaction} ticks after the last frame, within "
     f"{timeout_ticks} + {period_ticks}", 0 < reaction <= timeout_ticks + period_ticks, True),
    ("the input came back after the silence", bool(s and s[0]["recovered"]), True),
    # The safe reaction, on the model's side: the speed controller drives until the
    # silence; afterwards the command is stale, and no stale command drives.
    (f"drive torque applied before the silence ({len(driving)} states)", len(driving) > 0, False),
    (f"states recorded with a stale torque command ({len(stale)})", len(stale) >= 10, True),
    (f"no drive torque once the command is older than the timeout plus one period "
     f"({len(driven_while_stale)} states with it)", not driven_while_stale, False),
], verdict.overload(stats, expected_timeouts=1 + 3),
   "every fault detected and counted, silence reacted in time")
PY
