#!/usr/bin/env bash
# hil-ecu's traction controller closes its loop through hil-sim: a full-torque launch
# (2 x 800 Nm on the rear wheels, three times what the road can take) on a road of
# friction 0.3. The driven wheels' slip is the model's own (HIL_STATE over LCM), not
# the controller's estimate. Without traction control the wheels spin up; with it the
# slip stays near the 0.1 target and the car accelerates harder (peak friction beats
# sliding friction).
source "$(dirname "$0")/common.sh"

launch() {  # launch NAME [hil-ecu options]
  local name=$1
  shift
  start_recording "$out/$name.lcm"
  start_sim 12 --road-friction 0.3 --lcm-url "$lcm_url"
  "$hil_ecu" --config config/hil.yaml --interface "$iface" --mode launch --launch-torque-nm 800 \
    --duration 6 "$@" --summary-json "$out/$name.json" >"$out/$name.ecu.log"
  stop_sim >"$out/$name.sim.log"
  stop_recording "$out/$name.lcm" "$out/$name.csv" \
    sim_time_s,speed_over_ground_mps,wheel_slip_ratio_rl,wheel_slip_ratio_rr,commanded_drive_torque_Nm_rl
}
launch plain
launch traction --traction --slip-target 0.1

python3 - "$out" <<'PY'
import csv, statistics, sys
import verdict
def run(path):
    rows = list(csv.DictReader(open(path)))
    # HIL_STATE is the latest state when the monitor thread gets to it: on a loaded
    # machine not every tick, so the judgement asks for enough samples, not all.
    # Judged while the launch torque is applied and the car rolls (>= 3 m/s, where
    # slip ratio is well defined).
    driving = [i for i, r in enumerate(rows) if float(r["commanded_drive_torque_Nm_rl"]) > 0.0]
    judged = [r for r in rows[: driving[-1] + 1] if float(r["speed_over_ground_mps"]) >= 3.0
              ] if driving else []
    print(f"{path}: {len(rows)} states recorded, {len(judged)} judged")
    if len(judged) < 100:
        return None  # too few states at >= 3 m/s under torque to judge
    slip = [max(float(r["wheel_slip_ratio_rl"]), float(r["wheel_slip_ratio_rr"])) for r in judged]
    t = [float(r["sim_time_s"]) for r in judged]
    v = [float(r["speed_over_ground_mps"]) for r in judged]
    # Least-squares slope of speed over model time: the mean acceleration, independent
    # of how long each run lasted on a loaded machine.
    tm, vm = statistics.fmean(t), statistics.fmean(v)
    accel = sum((a - tm) * (b - vm) for a, b in zip(t, v)) / sum((a - tm) ** 2 for a in t)
    return statistics.median(slip), max(slip), accel
out = sys.argv[1]
plain, tc = run(f"{out}/plain.csv"), run(f"{out}/traction.csv")
stats = [verdict.sim_stats(f"{out}/{name}.sim.log") for name in ("plain", "traction")]
never_excused = [check for s in stats for check in verdict.rejection_checks(s, {})]
machine = [verdict.overload(s, expected_timeouts=3) for s in stats]
machine = "; ".join(m for m in machine if m) or None
if plain is None or tc is None:
    verdict.judge([*never_excused,
                   ("100 states or more at >= 3 m/s under torque in both runs", False, True)],
                  machine, "")
for name, r in (("without", plain), ("with", tc)):
    print(f"{name} traction control: slip median {r[0]:.3f}, max {r[1]:.3f}, "
          f"acceleration {r[2]:.2f} m/s^2")
verdict.judge([
    *never_excused,
    (f"without traction control the wheels spin: median slip {plain[0]:.3f} > 0.3",
     plain[0] > 0.3, True),
    (f"traction control holds the 0.1 target: median slip {tc[0]:.3f} <= 0.15",
     tc[0] <= 0.15, True),
    (f"no run-away: max slip {tc[1]:.3f} <= 0.3", tc[1] <= 0.3, True),
    # Peak friction (near slip 0.1) beats sliding friction: the controlled launch is faster.
    (f"acceleration {tc[2]:.2f} >= {plain[2]:.2f} m/s^2 spinning", tc[2] >= plain[2], True),
], machine, "traction control holds the driven wheels' slip near its target on a slippery road")
PY
