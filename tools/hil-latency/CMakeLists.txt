# Filled in by the hil-latency work.
