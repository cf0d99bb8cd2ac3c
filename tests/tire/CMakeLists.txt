# Filled in by the tire work.
