riser_add_bench(bench_dsmc SOURCES bench_dsmc.cpp LIBS riser_dsmc)
