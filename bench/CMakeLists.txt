# Google Benchmark programs: built by default, never run by ctest. See bench/RESULTS.md.
