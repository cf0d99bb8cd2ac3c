# Filled in by the hil-sim work.
