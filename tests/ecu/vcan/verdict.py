"""The verdict of a vcan integration test, shared by its scripts.

A check that holds passes. A check that fails is a failure, unless it is excusable
and there is evidence that the machine, not hil-sim, broke the run: hil-sim counted
missed deadlines, input timeouts the test did not cause or kernel drops, while its
own compute time per tick stayed below half a period and it rejected no valid frame
(hil-sim produces exactly that evidence itself when it ticks too slowly or rejects
good frames, so without those two conditions nothing is excused). "Stayed below"
allows one tick in a thousand at or above half a period: inside a virtual machine
the host takes the CPU away mid-tick now and then (stalls over 100 ms are measured
here), which no clock in the guest can tell from compute; a hil-sim that is too
slow for its period is slow in most ticks. An excused run is
reported SKIPPED with the reason, never passed. A check that cannot be judged (None)
makes the run a skip too, never a pass. Some checks are never excused: each fault
the test injects is counted exactly once under its cause (rejection_checks).
"""
import re
import sys

# The causes of hil-sim's "rejected:" line, in its order.
CAUSES = ("unknown id", "wrong length", "checksum", "counter", "non-finite", "out of range")


def sim_stats(log_path):
    """Counters from hil-sim's final statistics."""
    text = open(log_path).read()

    def number(pattern, kind=int):
        found = re.search(pattern, text)
        assert found, f"{log_path}: no '{pattern}' in hil-sim's final statistics"
        return kind(found.group(1))

    ticks = number(r"(\d+) ticks executed")
    misses = number(r"deadline misses: (\d+)")
    rejected = re.search(r"rejected: (\d+) \(" + ", ".join(c + r" (\d+)" for c in CAUSES) + r"\)",
                         text)
    assert rejected, f"{log_path}: no 'rejected:' line in hil-sim's final statistics"
    return {
        "periods": ticks + misses,
        "misses": misses,
        "period_us": number(r"period ([\d.]+) us", float),
        "compute_max_us": number(r"compute per tick: max ([\d.]+) us", float),
        "compute_over_half": number(r"(\d+) ticks at half a period or more"),
        "ticks": ticks,
        "timeouts": number(r"timeouts: (\d+)"),
        "rx_dropped": number(r"rx dropped by kernel (\d+)"),
        "rejected": int(rejected.group(1)),
        "rejected_by": dict(zip(CAUSES, map(int, rejected.groups()[1:]))),
        "text": text,
    }


def rejection_checks(stats, injected):
    """Never-excused checks: each injected fault counted exactly once under its cause
    (injected: cause -> frames, causes as in CAUSES), nothing else rejected, so no valid
    frame was rejected."""
    unknown = set(injected) - set(CAUSES)
    assert not unknown, f"unknown causes {unknown}"
    checks = [(f"rejected for {cause}: {stats['rejected_by'][cause]} == "
               f"{injected.get(cause, 0)} injected",
               stats["rejected_by"][cause] == injected.get(cause, 0), False) for cause in CAUSES]
    valid_rejected = stats["rejected"] - sum(injected.values())
    checks.append((f"valid frames rejected: {valid_rejected} == 0", valid_rejected == 0, False))
    return checks


def overload(stats, expected_timeouts, injected=None, max_miss_fraction=None):
    """Why the machine broke the run, or None when it cannot be blamed.
    expected_timeouts: the input timeouts the test caused itself (every input times out
    once when the ECU side stops before hil-sim; an injected silence adds one).
    injected: the faults the test injected, as for rejection_checks."""
    injected = injected or {}
    if stats["compute_over_half"] > 0.001 * stats["ticks"]:
        print(f"not excusable: hil-sim's compute took half a period or more in "
              f"{stats['compute_over_half']} of {stats['ticks']} ticks (max "
              f"{stats['compute_max_us']:.1f} us)")
        return None
    if stats["rejected"] != sum(injected.values()):
        print(f"not excusable: hil-sim rejected {stats['rejected']} frames where "
              f"{sum(injected.values())} faults were injected")
        return None
    reasons = []
    if stats["timeouts"] > expected_timeouts:
        reasons.append(f"{stats['timeouts']} input timeouts where the test caused "
                       f"{expected_timeouts}")
    if stats["rx_dropped"] > 0:
        reasons.append(f"{stats['rx_dropped']} frames dropped by the kernel (hil-sim's "
                       f"receive queue overflowed)")
    if max_miss_fraction is not None and stats["misses"] > max_miss_fraction * stats["periods"]:
        reasons.append(f"hil-sim missed {stats['misses']} of {stats['periods']} deadlines")
    return "; ".join(reasons) or None


def judge(checks, machine_fault, ok_text):
    """checks: (text, result True/False/None, excusable). Exits 0, 1 or 77."""
    for text, result, _ in checks:
        print({True: "ok          ", False: "FAIL        ", None: "NOT JUDGED  "}[result] + text)
    failed = [text for text, result, _ in checks if result is False]
    if failed and machine_fault and all(ex for _, result, ex in checks if result is False):
        print(f"SKIPPED: machine too loaded to judge: {machine_fault}")
        sys.exit(77)
    if failed:
        sys.exit("FAIL: " + "; ".join(failed))
    not_judged = [text for text, result, _ in checks if result is None]
    if not_judged:
        print("SKIPPED: not judged: " + "; ".join(not_judged))
        sys.exit(77)
    print("OK: " + ok_text)
