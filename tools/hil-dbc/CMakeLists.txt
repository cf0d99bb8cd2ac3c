# Filled in by the hil-dbc work.
