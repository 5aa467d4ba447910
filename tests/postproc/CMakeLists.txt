riser_add_test(test_postproc_agglomerates SOURCES test_agglomerates.cpp
               LIBS riser_postproc LABELS postproc TIMEOUT 120)
