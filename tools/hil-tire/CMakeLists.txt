# Filled in by the hil-tire work.
