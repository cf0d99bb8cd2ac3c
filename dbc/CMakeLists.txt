# Filled in by the dbc work.
