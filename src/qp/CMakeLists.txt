# The QP solver (depends on common and Eigen only).
slopenav_module(qp
  SOURCES admm_solver.cpp admm_settings.cpp active_set_polisher.cpp ruiz_scaling.cpp
  DEPS slopenav::common Eigen3::Eigen)

# An independent reference solution of the same QPs by Ipopt (interior point), for the tests and
# the benchmark only; the solver itself does not depend on it. Built when Ipopt is found.
if(TARGET PkgConfig::IPOPT)
  slopenav_module(qp_reference
    SOURCES ipopt_reference.cpp
    DEPS slopenav::qp PkgConfig::IPOPT)
endif()
