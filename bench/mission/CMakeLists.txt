# mission benchmarks
