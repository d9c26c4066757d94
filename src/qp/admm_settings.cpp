#include <cmath>
#include <stdexcept>
#include <string>

#include "slopenav/common/config.hpp"
#include "slopenav/qp/admm_solver.hpp"

namespace slopenav::qp {

std::optional<AdmmSettings::Problem> AdmmSettings::firstProblem() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(rho_min)) return Problem{"rho_min", "must be a positive number"};
  if (!positive(rho_max) || rho_max < rho_min) return Problem{"rho_max", "must be a number >= rho_min"};
  if (!positive(rho) || rho < rho_min || rho > rho_max)
    return Problem{"rho", "must lie in [rho_min, rho_max]"};
  if (!positive(equality_rho_factor)) return Problem{"equality_rho_factor", "must be a positive number"};
  if (!positive(sigma)) return Problem{"sigma", "must be a positive number"};
  if (!(alpha > 0.0 && alpha < 2.0)) return Problem{"alpha", "must lie in (0, 2)"};
  if (!(eps_abs >= 0.0 && eps_rel >= 0.0 && eps_abs + eps_rel > 0.0 && std::isfinite(eps_abs + eps_rel))) {
    return Problem{"eps_abs", "eps_abs and eps_rel must be >= 0 and not both 0"};
  }
  if (!positive(eps_primal_infeasible)) return Problem{"eps_primal_infeasible", "must be a positive number"};
  if (!positive(eps_dual_infeasible)) return Problem{"eps_dual_infeasible", "must be a positive number"};
  if (max_iterations < 1) return Problem{"max_iterations", "must be >= 1"};
  if (check_interval < 1) return Problem{"check_interval", "must be >= 1"};
  if (adaptive_rho_interval < 1 || adaptive_rho_interval % check_interval != 0) {
    return Problem{"adaptive_rho_interval", "must be a positive multiple of check_interval"};
  }
  if (!(adaptive_rho_tolerance > 1.0 && std::isfinite(adaptive_rho_tolerance))) {
    return Problem{"adaptive_rho_tolerance", "must be a number > 1"};
  }
  if (scaling_passes < 0) return Problem{"scaling_passes", "must be >= 0"};
  if (!positive(polish_tolerance)) return Problem{"polish_tolerance", "must be a positive number"};
  if (!positive(polish_regularization)) return Problem{"polish_regularization", "must be a positive number"};
  if (polish_refinement_iterations < 0) return Problem{"polish_refinement_iterations", "must be >= 0"};
  if (polish_active_set_rounds < 0) return Problem{"polish_active_set_rounds", "must be >= 0"};
  return std::nullopt;
}

void AdmmSettings::validate() const {
  if (const auto problem = firstProblem()) {
    throw std::invalid_argument(std::string("QP solver setting '") + problem->key + "' " + problem->what);
  }
}

AdmmSettings AdmmSettings::fromYaml(const ConfigNode& node) {
  AdmmSettings s;
  node.read("rho", s.rho, Range::positive());
  node.read("rho_min", s.rho_min, Range::positive());
  node.read("rho_max", s.rho_max, Range::positive());
  node.read("equality_rho_factor", s.equality_rho_factor, Range::closed(1.0, 1e6));
  node.read("sigma", s.sigma, Range{0.0, 1.0, true, false});
  node.read("alpha", s.alpha, Range::open(0.0, 2.0));
  node.read("eps_abs", s.eps_abs, Range::closed(0.0, 1.0));
  node.read("eps_rel", s.eps_rel, Range::closed(0.0, 1.0));
  node.read("eps_primal_infeasible", s.eps_primal_infeasible, Range{0.0, 1.0, true, false});
  node.read("eps_dual_infeasible", s.eps_dual_infeasible, Range{0.0, 1.0, true, false});
  node.read("max_iterations", s.max_iterations, 1, 1000000);
  node.read("check_interval", s.check_interval, 1, 1000);
  node.read("adaptive_rho", s.adaptive_rho);
  node.read("adaptive_rho_interval", s.adaptive_rho_interval, 1, 100000);
  node.read("adaptive_rho_tolerance", s.adaptive_rho_tolerance, Range{1.0, 1e6, true, false});
  node.read("scaling_passes", s.scaling_passes, 0, 100);
  node.read("polish", s.polish);
  node.read("polish_tolerance", s.polish_tolerance, Range{0.0, 1.0, true, false});
  node.read("polish_regularization", s.polish_regularization, Range{0.0, 1.0, true, false});
  node.read("polish_refinement_iterations", s.polish_refinement_iterations, 0, 100);
  node.read("polish_active_set_rounds", s.polish_active_set_rounds, 0, 100);
  if (const auto problem = s.firstProblem()) node.fail(problem->key, problem->what);
  return s;
}

}  // namespace slopenav::qp
