# tools: the periskin CLI and benchmarks
add_subdirectory(periskin)
