# The coupled aeroelastic system (issue 14): surface mapping and the coupled right-hand side.
dela_add_test(test_coupled_surface_map SOURCES test_surface_map.cpp LABELS unit LIBS dela_coupled)
dela_add_test(test_coupled_rhs SOURCES test_coupled_rhs.cpp LABELS verification LIBS dela_coupled)
dela_add_test(test_coupled_time SOURCES test_coupled_time.cpp LABELS verification LIBS dela_coupled)
dela_add_test(test_coupled_wing_section SOURCES test_wing_section.cpp LABELS unit LIBS dela_coupled)
dela_add_test(test_coupled_wing_case SOURCES test_wing_case.cpp LABELS unit LIBS dela_coupled)
dela_add_test(test_coupled_panel_channel SOURCES test_panel_channel.cpp LABELS unit LIBS dela_fem)
dela_add_test(test_coupled_fields SOURCES test_coupled_fields.cpp LABELS unit LIBS dela_coupled)
