# obscura-bench's error arithmetic on cases whose error is known (not its timings).
obscura_add_gtest(bench_tests bench_metrics_test.cpp)
target_link_libraries(bench_tests PRIVATE obscura_bench_metrics)
