# Filled in by the hil-ecu work.
