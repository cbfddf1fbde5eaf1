# Validation tests of the EMT engine against independent answers (analytic, phasor).
nmg_add_test(nmg_emt_tests
  SOURCES
    breaker_test.cpp
    controlled_source_test.cpp
    critical_damping_test.cpp
    error_paths_test.cpp
    fixed_pattern_solve_test.cpp
    line_section_test.cpp
    phasor_test.cpp
    power_balance_test.cpp
    rlc_analytic_test.cpp
    transformer_test.cpp
  LIBS nmg_emt
  LABELS unit)

# Replaces the global operator new, so it is an executable of its own.
nmg_add_test(nmg_emt_no_allocation_tests
  SOURCES no_allocation_test.cpp
  LIBS nmg_emt nmg::klu
  LABELS unit)
