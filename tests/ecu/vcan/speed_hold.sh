#!/usr/bin/env bash
# Closed loop through the whole chain: hil-ecu's speed PI commands torque, hil-sim
# decodes it, steps the model and encodes wheel speeds, hil-ecu closes the loop on
# them. Must reach 20 m/s and then hold it within 2 % for at least 10 s.
source "$(dirname "$0")/common.sh"
start_sim 60
"$hil_ecu" --config config/hil.yaml --interface "$iface" --mode speed --target-speed-mps 20 \
  --duration 40 --settle-s 5 --summary-json "$out/hil-ecu.json"
stop_sim
python3 - "$out/hil-ecu.json" "$out/hil-sim.log" <<'PY'
import json, sys
import verdict
r = json.load(open(sys.argv[1]))
stats = verdict.sim_stats(sys.argv[2])
print(f"reached at {r['speed_reached_s']:.2f} s, judged {r['speed_hold_s']:.2f} s, "
      f"mean {r['speed_hold_mean_mps']:.3f} m/s, max error {r['speed_hold_max_error_mps']:.3f} m/s")
verdict.judge([
    *verdict.rejection_checks(stats, {}),
    ("SIM_Status seen by hil-ecu", bool(r["sim_status_seen"]), False),
    ("20 m/s reached", r["speed_reached_s"] >= 0, True),
    (f"held {r['speed_hold_s']:.2f} s >= 10 s", r["speed_hold_s"] >= 10.0, True),
    (f"max error {r['speed_hold_max_error_mps']:.3f} m/s <= 2 % of 20 m/s",
     r["speed_hold_max_error_mps"] <= 0.02 * 20.0, True),
], verdict.overload(stats, expected_timeouts=3), "speed hold within 2 %")
PY
