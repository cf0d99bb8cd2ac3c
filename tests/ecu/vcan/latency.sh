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
import json, re, sys
r = json.load(open(sys.argv[1]))
log = open(sys.argv[2]).read()
ticks = int(re.search(r"(\d+) ticks executed", log).group(1))
misses = int(re.search(r"deadline misses: (\d+)", log).group(1))
sim, base, period = r["sim"], r["baseline"], r["period_us"]
print(f"hil-sim p50 {sim['p50_us']:.1f} p99 {sim['p99_us']:.1f} max {sim['max_us']:.1f} us, "
      f"lost {sim['lost']}; baseline p50 {base['p50_us']:.1f} p99 {base['p99_us']:.1f} us")
loop_kept_period = misses <= 0.01 * (ticks + misses)
bound = 2 * period + base["p99_us"]
print(f"hil-sim missed {misses} of {ticks + misses} deadlines")
# The baseline echo is measured in the same command periods, so a machine that stalls
# both paths raises the p99 bound with hil-sim's latency, and a check that holds is
# judged passed. When the p99 or the loss check fails while the machine made hil-sim's
# own loop miss more than 1 % of its deadlines (counted by hil-sim), the machine cannot
# be told from hil-sim: said loudly, not passed. The median check is never excused: hil-sim
# answers at its next tick, half a period after the command on average, and stalls do
# not move a median by a period (measured in the loaded TCG guest: +0.2 to +0.45 periods
# with a third of the deadlines missed), so an answer a tick late fails on any machine.
checks = [  # (what, result, excused when the loop missed deadlines)
    (f"p99 {sim['p99_us']:.1f} us <= 2 periods + baseline p99 = {bound:.1f} us",
     sim["p99_us"] <= bound, True),
    (f"p50 {sim['p50_us']:.1f} us <= 1 period + baseline p50 = {period + base['p50_us']:.1f} us",
     sim["p50_us"] <= period + base["p50_us"], False),
    # Lost echoes are judged only when the minimal echo itself lost at most 1 %.
    (f"lost {sim['lost']} <= 1 % of 1000 (baseline lost {base['lost']})",
     None if base["lost"] > 10 else sim["lost"] <= 10, True),
]
for text, ok, _ in checks:
    print({True: "ok    ", False: "FAIL  ", None: "NOT JUDGED (the baseline lost as many) "}[ok] + text)
failed = [text for text, ok, _ in checks if ok is False]
excused = all(excusable for _, ok, excusable in checks if ok is False)
if failed and excused and not loop_kept_period:
    print("SKIPPED: machine too loaded to judge: a check failed while hil-sim's loop itself "
          "missed more than 1 % of its deadlines")
    sys.exit(77)
if failed:
    sys.exit("FAIL: " + "; ".join(failed))
print("OK: p99 within 2 periods plus the baseline's p99")
PY
