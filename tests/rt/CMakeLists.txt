# Filled in by the rt work.
