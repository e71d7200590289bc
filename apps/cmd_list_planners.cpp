#include <iostream>

#include "apps/commands.h"
#include "planners/registry.h"
#include "sim/strict_yaml.h"

namespace depbench::apps {

int BadInput(const std::string& message) {
  std::cerr << "depbench: " << sim::yaml::Escape(message) << "\n";  // one line, whatever it echoes
  return kExitBadInput;
}

int IoFailure(const std::string& message) {
  std::cerr << "depbench: " << message << "\n";
  return kExitIoFailure;
}

void AddListPlannersCommand(CLI::App& app, int* exit_code) {
  CLI::App* cmd = app.add_subcommand("list-planners", "Name every planner, one line each.");
  static bool params = false;
  cmd->add_flag("--params", params,
                "Also print each planner's parameters: default, unit, allowed values, source");
  cmd->callback([exit_code] {
    for (const planners::PlannerInfo& info : planners::AllPlanners()) {
      std::cout << info.name << "  " << info.summary << "\n";
      if (params) {
        const auto config = info.default_config();
        std::cout << "\n" << (config->field_count() ? planners::ParamsMarkdown(*config)
                                                     : std::string("(no parameters)\n"))
                  << "\n";
      }
    }
    *exit_code = kExitOk;
  });
}

}  // namespace depbench::apps
