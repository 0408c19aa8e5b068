# The research tools of src/app that have no other home.
dela_add_test(test_neutral_point SOURCES test_neutral_point.cpp LABELS verification)
dela_add_test(test_validate_rows SOURCES test_validate_rows.cpp LABELS unit)
