riser_add_bench(bench_run_output SOURCES bench_run_output.cpp LIBS riser_core)
riser_add_bench(bench_checkpoint SOURCES bench_checkpoint.cpp LIBS riser_core)
