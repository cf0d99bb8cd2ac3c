#!/usr/bin/env bash
# Each fault hil-ecu injects is detected and counted by hil-sim exactly once under its
# cause, and a silent torque command is put into timeout on the tick after its timeout
# (3.5 cycle times = 35 ms), measured in hil-sim's own ticks (SIM_Status.TickCounter,
# sent every tick); the safe reaction is checked on the model's side (HIL_STATE over
# LCM): once the torque command is older than its timeout plus one loop period, no
# wheel gets drive torque. Corrupt frames are injected one at a time, 100 ms apart.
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
import csv, json, sys
import verdict
ecu = json.load(open(sys.argv[1]))
stats = verdict.sim_stats(sys.argv[2])
states = list(csv.DictReader(open(sys.argv[3])))
torque_fields = [f"commanded_drive_torque_Nm_{w}" for w in ("fl", "fr", "rl", "rr")]
timeout_ns, period_ns = 35_000_000, 1_000_000
stale = [r for r in states if int(r["input_age_ns_0"]) > timeout_ns + period_ns]
driven_while_stale = [r for r in stale if any(float(r[f]) != 0.0 for f in torque_fields)]
driving = [r for r in states if float(r["commanded_drive_torque_Nm_rl"]) > 0.0]
print(f"HIL_STATE: {len(states)} states, {len(driving)} with drive torque, {len(stale)} with the "
      f"torque command older than {(timeout_ns + period_ns) // 1_000_000} ms, "
      f"{len(driven_while_stale)} of those with drive torque")
rejected = stats["rejected_by"]
f = ecu["faults"]
print(f"hil-sim: rejected {rejected}, timeouts {stats['timeouts']}; hil-ecu injected {f}")
s = ecu["silences"]
reaction = s[0]["reaction_ticks"] if len(s) == 1 else -1
print(f"silence: timeout reported {reaction} ticks after the last accepted frame, "
      f"recovered: {s[0]['recovered'] if s else None}")
timeout_ticks = timeout_ns // period_ns
# Unknown ids: hil-sim's receive filters admit only its input ids, so the kernel drops
# the 20 injected ones before hil-sim sees them: 0 counted is the expected outcome.
injected = {"checksum": 3, "counter": 3 + 1, "wrong length": 2}
verdict.judge([
    ("hil-ecu injected 3 wrong CRCs, 3 stuck counters, 1 jump, 2 short frames, 20 unknown ids",
     f["wrong-crc"] == 3 and f["stuck-counter"] == 3 and f["skip-counter"] == 1
     and f["wrong-dlc"] == 2 and f["unknown-ids"] == 20, False),
    *verdict.rejection_checks(stats, injected),
    # The timeout is hil-sim's own arithmetic in its own ticks: it never fires early.
    (f"timeout on SIM_Status {reaction} ticks after the last accepted frame, not before "
     f"{timeout_ticks} + 1", reaction >= timeout_ticks + 1, False),
    # Later only when the machine stalled hil-sim (skipped ticks) or lost status frames.
    (f"timeout on SIM_Status exactly on tick {timeout_ticks} + 1 after the last frame",
     reaction == timeout_ticks + 1, True),
    ("the input came back after the silence", bool(s and s[0]["recovered"]), True),
    # The safe reaction, on the model's side: the speed controller drives until the
    # silence; afterwards the command is stale, and no stale command drives.
    (f"drive torque applied before the silence ({len(driving)} states)", len(driving) > 0, False),
    (f"states recorded with a stale torque command ({len(stale)})", len(stale) >= 10, True),
    (f"no drive torque once the command is older than the timeout plus one period "
     f"({len(driven_while_stale)} states with it)", not driven_while_stale, False),
], verdict.overload(stats, expected_timeouts=1 + 3, injected=injected),
   "every fault counted once under its cause, silence reacted on its tick")
PY
