# Filled in by the can work.
