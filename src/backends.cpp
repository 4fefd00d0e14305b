#include "sextic/backends.hpp"

#include <mutex>

#include "sextic/collision/checker.hpp"
#include "sextic/optimizers/optimizer.hpp"
#if SEXTIC_WITH_NLOPT
#include "sextic/optimizers/nlopt_optimizer.hpp"
#endif
#if SEXTIC_WITH_IPOPT
#include "sextic/optimizers/ipopt_optimizer.hpp"
#endif
#if SEXTIC_WITH_PAGMO
#include "sextic/optimizers/pagmo_optimizer.hpp"
#include "sextic/optimizers/pareto_optimizer.hpp"
#endif
#if SEXTIC_WITH_FCL
#include "sextic/collision/fcl_checker.hpp"
#endif
#if SEXTIC_WITH_OMPL
#include "sextic/optimizers/ompl_optimizer.hpp"
#endif
#if SEXTIC_WITH_URDF
#include "sextic/config/motionbenchmaker.hpp"
#include "sextic/config/urdf.hpp"
#endif

namespace sextic {

void register_backends() {
  static std::once_flag once;
  std::call_once(once, [] {
    [[maybe_unused]] OptimizerRegistry& optimizers = OptimizerRegistry::instance();
    [[maybe_unused]] CheckerRegistry& checkers = CheckerRegistry::instance();
    // The order is the order of `sextic list` and of every "available: ..." message.
#if SEXTIC_WITH_NLOPT
    optimizers.add(NloptOptimizer::registry_entry());
#endif
#if SEXTIC_WITH_IPOPT
    optimizers.add(IpoptOptimizer::registry_entry());
#endif
#if SEXTIC_WITH_NLOPT
    for (OptimizerEntry& entry : NloptOptimizer::short_entries()) optimizers.add(std::move(entry));
#endif
#if SEXTIC_WITH_PAGMO
    optimizers.add(PagmoOptimizer::registry_entry());
    for (OptimizerEntry& entry : PagmoOptimizer::short_entries()) optimizers.add(std::move(entry));
    for (OptimizerEntry& entry : ParetoOptimizer::registry_entries()) optimizers.add(std::move(entry));
#endif
#if SEXTIC_WITH_OMPL
    optimizers.add(OmplOptimizer::registry_entry());
#endif
#if SEXTIC_WITH_FCL
    checkers.add(FclChecker::registry_entry());
#endif
#if SEXTIC_WITH_URDF
    set_urdf_loader(load_urdf_model);
    set_srdf_reader(load_srdf);
#endif
  });
}

std::vector<std::string> built_backends() {
  std::vector<std::string> names;
#if SEXTIC_WITH_NLOPT
  names.emplace_back("nlopt");
#endif
#if SEXTIC_WITH_IPOPT
  names.emplace_back("ipopt");
#endif
#if SEXTIC_WITH_PAGMO
  names.emplace_back("pagmo");
#endif
#if SEXTIC_WITH_FCL
  names.emplace_back("fcl");
#endif
#if SEXTIC_WITH_OMPL
  names.emplace_back("ompl");
#endif
#if SEXTIC_WITH_URDF
  names.emplace_back("urdf");
#endif
  return names;
}

}  // namespace sextic
