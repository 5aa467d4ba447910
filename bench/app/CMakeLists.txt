riser_add_bench(bench_coupled_step SOURCES bench_coupled_step.cpp LIBS riser_app)
target_compile_definitions(bench_coupled_step PRIVATE RISER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
