#!/usr/bin/env bash
# hil-latency against hil-sim on real vcan: hil-sim's round trip p99 must stay within
# two loop periods plus the baseline echo's p99, measured in the same run, its median
# within one period of the baseline's, and at most 1 % of its echoes lost.
source "$(dirname "$0")/common.sh"
start_sim 30
"$hil_latency" --interface "$iface" measure --config config/hil.yaml --count 1000 \
  --json "$out/latency.json"
stop_sim
python3 - "$out/latency.json" "$out/hil-sim.log" <<'PY'
import json, sys
import verdict
r = json.load(open(sys.argv[1]))
stats = verdict.sim_stats(sys.argv[2])
sim, base, period = r["sim"], r["baseline"], r["period_us"]
print(f"hil-sim p50 {sim['p50_us']:.1f} p99 {sim['p99_us']:.1f} max {sim['max_us']:.1f} us, "
      f"lost {sim['lost']}; baseline p50 {base['p50_us']:.1f} p99 {base['p99_us']:.1f} us; "
      f"hil-sim missed {stats['misses']} of {stats['periods']} deadlines")
bound = 2 * period + base["p99_us"]
# The baseline echo is measured in the same command periods, so a machine that stalls
# both paths raises the p99 bound with hil-sim's latency. The p99 and the loss check
# are excused (reported SKIPPED) when hil-sim counted more than 1 % missed deadlines:
# the machine then cannot be told from hil-sim. The median check is never excused:
# hil-sim answers at its next tick, half a period after the command on average, and
# stalls do not move a median by a period (measured in the loaded TCG guest: +0.2 to
# +0.45 periods with a third of the deadlines missed), so an answer a tick late fails
# on any machine.
verdict.judge([
    *verdict.rejection_checks(stats, {}),
    (f"p99 {sim['p99_us']:.1f} us <= 2 periods + baseline p99 = {bound:.1f} us",
     sim["p99_us"] <= bound, True),
    (f"p50 {sim['p50_us']:.1f} us <= 1 period + baseline p50 = {period + base['p50_us']:.1f} us",
     sim["p50_us"] <= period + base["p50_us"], False),
    # Lost echoes are judged only when the minimal echo itself lost at most 1 %.
    (f"lost {sim['lost']} <= 1 % of 1000 (baseline lost {base['lost']})",
     None if base["lost"] > 10 else sim["lost"] <= 10, True),
], verdict.overload(stats, expected_timeouts=3, max_miss_fraction=0.01),
   "p99 within 2 periods plus the baseline's p99")
PY
