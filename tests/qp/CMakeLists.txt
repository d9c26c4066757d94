slopenav_test(test_qp
  SOURCES test_admm_solver.cpp
  DEPS slopenav::qp)
# Against Ipopt on randomised MPC-shaped QPs (built by the MPC itself) and generic ones.
if(TARGET slopenav::qp_reference)
  slopenav_test(test_qp_oracle
    SOURCES test_admm_oracle.cpp
    DEPS slopenav::qp slopenav::qp_reference slopenav::control)
endif()
# Replaces malloc to count allocations, so it runs in an executable of its own.
slopenav_test(test_qp_allocation
  SOURCES test_qp_allocation.cpp
  DEPS slopenav::qp)
