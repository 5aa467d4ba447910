# particles tests: parcels, drag laws (contract over the registry), motion, boundaries and the
# vectorised fast paths. Label particles.
riser_add_test(particles_tests
  SOURCES test_parcels.cpp test_cell_statistics.cpp test_terminal_velocity.cpp test_drag.cpp test_motion.cpp test_boundaries.cpp test_fastpaths.cpp
          test_wall_sampling.cpp test_interphase_rows.cpp test_obstacle_contacts.cpp
  LIBS riser_dsmc GSL::gsl
  LABELS particles TIMEOUT 300)
