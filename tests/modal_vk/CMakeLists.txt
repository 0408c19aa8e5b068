# Tests of the modal von Kármán plate (issue 3).
dela_add_test(test_modal_vk_unit
  SOURCES test_basis.cpp test_model.cpp test_lco_assess.cpp test_guards.cpp
    test_lco_continuation.cpp
  LABELS unit)
dela_add_test(test_modal_vk_verification
  SOURCES test_verification.cpp
  LABELS verification)
