# The engine: mission runs, clocks, worker pool, trace.
