"""The verdict of a vcan integration test, shared by its scripts.

A check that holds passes. A check that fails is a failure, unless it is excusable
and hil-sim's own statistics show that the machine, not hil-sim, broke the run
(hil-sim counts every missed deadline, input timeout and kernel drop): then the run
is reported SKIPPED with the reason, never passed. A check that cannot be judged
(None) is said so.
"""
import re
import sys


def sim_stats(log_path):
    """Counters from hil-sim's final statistics."""
    text = open(log_path).read()

    def number(pattern):
        found = re.search(pattern, text)
        assert found, f"{log_path}: no '{pattern}' in hil-sim's final statistics"
        return int(found.group(1))

    ticks = number(r"(\d+) ticks executed")
    misses = number(r"deadline misses: (\d+)")
    return {
        "periods": ticks + misses,
        "misses": misses,
        "timeouts": number(r"timeouts: (\d+)"),
        "rx_dropped": number(r"rx dropped by kernel (\d+)"),
        "text": text,
    }


def overload(stats, expected_timeouts, max_miss_fraction=None):
    """Why the machine broke the run, or None. expected_timeouts: the input timeouts the
    test caused itself (every input times out once when the ECU side stops before
    hil-sim; an injected silence adds one). Any other timeout means the ECU's frames
    arrived more than a timeout late: the machine stalled the sender or hil-sim."""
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
    print("OK: " + ok_text)
