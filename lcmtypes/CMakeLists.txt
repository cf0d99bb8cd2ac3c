# Filled in by the lcmtypes work.
