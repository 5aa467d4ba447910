riser_add_bench(bench_dem SOURCES bench_dem.cpp LIBS riser_dem)
