# obscura-bench's error arithmetic on cases whose error is known (not its timings), and the heap
# set-up every program makes (counted in page faults).
obscura_add_gtest(bench_tests bench_metrics_test.cpp heap_test.cpp)
target_link_libraries(bench_tests PRIVATE obscura_bench_metrics)
