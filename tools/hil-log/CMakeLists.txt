# Filled in by the hil-log work.
