# Filled in by the sevendof work.
