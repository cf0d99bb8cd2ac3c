# Filled in by the lcm work.
