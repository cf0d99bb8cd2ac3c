# Filled in by the ecu work.
