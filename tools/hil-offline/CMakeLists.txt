# Filled in by the hil-offline work.
