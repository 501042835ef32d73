# Benchmarks: added by each part of the work.
