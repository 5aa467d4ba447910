riser_add_bench(gas_bench SOURCES bench_gas_step.cpp LIBS riser_gas)
