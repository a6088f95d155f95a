# tools: the periskin CLI and benchmarks
