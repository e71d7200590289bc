#include "apps/run_support.h"

#include <filesystem>

#include "report/atomic_file.h"
#include "report/plot/plot.h"
#include "report/run_json.h"
#include "sim/scenario_io.h"

namespace depbench::apps {

bool LoadScenarioWithSettings(const std::string& path, const std::vector<std::string>& settings,
                              sim::Scenario* scenario, std::string* error) {
  if (!sim::LoadScenarioFile(path, scenario, error)) return false;
  return settings.empty() || sim::ApplySettings(scenario, settings, error);
}

bool CheckOutputDir(const std::string& dir, bool force, std::string* error) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return true;
  if (!std::filesystem::is_directory(dir, ec)) {
    *error = dir + ": exists and is not a folder";
    return false;
  }
  if (!force && !std::filesystem::is_empty(dir, ec)) {
    *error = dir + ": folder is not empty; pass --force to overwrite it or choose another --out";
    return false;
  }
  return true;
}

bool WriteRun(const std::string& dir, const sim::Scenario& scenario, const sim::RunRecord& record,
              const RunOutputOptions& options, report::RunMetrics* metrics_out,
              report::CpuMetrics* cpu_out, std::string* error) {
  const report::RunMetrics metrics = report::ComputeRunMetrics(scenario, record);
  const report::CpuMetrics cpu = report::ComputeCpuMetrics(scenario, record);
  report::RunFiles files;
  files.cycles_json = options.cycles;
  if (!report::WriteRunDirectory(dir, scenario, record, metrics, &cpu, files, error)) return false;
  if (options.png) {
    const std::filesystem::path base(dir);
    const report::PlotOptions plot;
    std::vector<unsigned char> png;
    if (!report::RenderTrajectoryPng(scenario, record, plot, &png, error) ||
        !report::WritePngFile((base / "trajectory.png").string(), png, error) ||
        !report::RenderTimeSeriesPng(record, plot, &png, error) ||
        !report::WritePngFile((base / "timeseries.png").string(), png, error)) {
      return false;
    }
  }
  if (metrics_out) *metrics_out = metrics;
  if (cpu_out) *cpu_out = cpu;
  return true;
}

}  // namespace depbench::apps
