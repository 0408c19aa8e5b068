# Piston-theory load (yawed flow) and follower pressure against closed forms.
dela_add_test(test_piston_theory SOURCES test_piston_theory.cpp LABELS unit verification)
dela_add_test(test_piston_flutter_guard SOURCES test_flutter_guard.cpp LABELS verification)
dela_add_test(test_piston_lco_resume SOURCES test_lco_resume.cpp test_lco_continuation.cpp
  LABELS unit)
dela_add_test(test_plate_inplane_inertia SOURCES test_inplane_inertia.cpp LABELS unit verification)
