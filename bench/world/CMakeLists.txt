# world benchmarks
