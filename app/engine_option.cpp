#include "app/engine_option.h"

#include "engine/io/design_file.h"
#include "engine/parsing/project_reader.h"
#include "engine/problem/navigation_problem.h"

namespace squama::app {

NavigationProblem load_problem(const std::string& project_file, const std::string& design_file,
                               const std::string& engine, const ScaleLibrary& scales) {
  if (engine.empty()) return load_navigation_problem(project_file, design_file, scales);
  Project project = read_project(project_file, scales);
  if (!design_file.empty()) apply_design_file(design_file, project);
  apply_engine_option(engine, project);
  return navigation_problem(std::move(project), scales);
}

std::unique_ptr<NavigationProblem> reference_problem(const NavigationProblem& problem,
                                                     const ScaleLibrary& scales) {
  if (problem.model->engine() == SimEngine::simbody) return nullptr;
  Project project = problem.project;
  project.sim.engine = SimEngine::simbody;
  return std::make_unique<NavigationProblem>(navigation_problem(std::move(project), scales));
}

}  // namespace squama::app
