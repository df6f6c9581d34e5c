#include "app/engine_option.h"

#include "engine/problem/navigation_problem.h"

namespace squama::app {

std::unique_ptr<NavigationProblem> reference_problem(const NavigationProblem& problem,
                                                     const ScaleLibrary& scales) {
  if (problem.model->engine() == SimEngine::simbody) return nullptr;
  Project project = problem.project;
  project.sim.engine = SimEngine::simbody;
  return std::make_unique<NavigationProblem>(navigation_problem(std::move(project), scales));
}

}  // namespace squama::app
