#include <iostream>

#include "apps/commands.h"
#include "planners/registry.h"

namespace depbench::apps {

int BadInput(const std::string& message) {
  std::cerr << "depbench: " << message << "\n";
  return kExitBadInput;
}

void AddListPlannersCommand(CLI::App& app, int* exit_code) {
  CLI::App* cmd = app.add_subcommand("list-planners", "Name every planner, one line each.");
  cmd->callback([exit_code] {
    for (const planners::PlannerInfo& info : planners::AllPlanners()) {
      std::cout << info.name << "  " << info.summary << "\n";
    }
    *exit_code = kExitOk;
  });
}

}  // namespace depbench::apps
