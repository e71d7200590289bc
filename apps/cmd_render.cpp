// `depbench render RUN.json... --out FILE.png`: redraws pictures from saved run folders.
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "report/atomic_file.h"
#include "report/plot/plot.h"
#include "report/run_json.h"
#include "sim/strict_yaml.h"

namespace depbench::apps {
namespace {

struct RenderArgs {
  std::vector<std::string> runs;
  std::string out;
  bool timeseries = false;
  int width_px = 1600;
  bool force = false;
  std::string view;  // "xmin,ymin,xmax,ymax", m
  std::string rasterizer = "builtin";
};

// "xmin,ymin,xmax,ymax" (m) to the view rectangle; false when it is not four numbers with
// min below max.
bool ParseView(const std::string& text, std::pair<sim::Vec2, sim::Vec2>* out) {
  double v[4];
  std::size_t begin = 0;
  for (int i = 0; i < 4; ++i) {
    const std::size_t comma = text.find(',', begin);
    if ((i < 3) != (comma != std::string::npos)) return false;
    const std::string part = text.substr(begin, i < 3 ? comma - begin : std::string::npos);
    if (!sim::yaml::ParseNumberText(part, &v[i])) return false;
    begin = comma + 1;
  }
  if (!(v[0] < v[2]) || !(v[1] < v[3])) return false;
  *out = {sim::Vec2(v[0], v[1]), sim::Vec2(v[2], v[3])};
  return true;
}

// A suite's kept run names its label (dep.jackal, dep_paper) in run.json; folders of older
// suites have it only in the sibling trial_<k>.json. The label, or empty for a folder `run`
// wrote.
std::string SuiteLabel(const std::string& run_json) {
  std::string text;
  if (report::ReadFile(run_json, &text, nullptr)) {
    const nlohmann::json run = nlohmann::json::parse(text, nullptr, false);
    if (run.is_object() && run.contains("label") && run["label"].is_string()) {
      return run["label"].get<std::string>();
    }
  }
  const std::filesystem::path folder = std::filesystem::path(run_json).parent_path();
  if (folder.filename().string().rfind("trial_", 0) != 0) return "";
  const std::filesystem::path sibling =
      folder.parent_path() / (folder.filename().string() + ".json");
  if (!report::ReadFile(sibling.string(), &text, nullptr)) return "";
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || !j.contains("label") || !j["label"].is_string()) return "";
  return j["label"].get<std::string>();
}

int Render(const RenderArgs& args) {
  std::vector<sim::Scenario> scenarios(args.runs.size());
  std::vector<sim::RunRecord> records(args.runs.size());
  std::string error;
  for (std::size_t i = 0; i < args.runs.size(); ++i) {
    if (!report::ReadRunDirectory(args.runs[i], &scenarios[i], &records[i], &error)) {
      return BadInput(error);
    }
    const std::string label = SuiteLabel(args.runs[i]);
    if (!label.empty()) records[i].planner = label;  // the titles show the label, as the suite's
    if (scenarios[i].name != scenarios[0].name) {
      return BadInput(args.runs[i] + ": scenario '" + scenarios[i].name + "' differs from '" +
                      scenarios[0].name + "' of " + args.runs[0] + " (a comparison needs one map)");
    }
  }
  if (args.timeseries && args.runs.size() != 1) {
    return BadInput("--timeseries draws one run; give exactly one RUN.json");
  }
  std::error_code ec;
  if (!args.force && std::filesystem::exists(args.out, ec)) {
    return BadInput(args.out + ": exists; pass --force to overwrite it");
  }
  report::PlotOptions options;
  options.width_px = args.width_px;
  options.rasterizer =
      args.rasterizer == "osmesa" ? report::Rasterizer::kOsMesa : report::Rasterizer::kBuiltIn;
  if (!args.view.empty()) {
    std::pair<sim::Vec2, sim::Vec2> view;
    if (!ParseView(args.view, &view)) {
      return BadInput("--view: must be xmin,ymin,xmax,ymax in m with min below max, got '" +
                      args.view + "'");
    }
    options.view = view;
  }
  if (!options.Validate(&error)) return BadInput("--width: " + error);
  std::vector<unsigned char> png;
  bool ok = false;
  if (args.timeseries) {
    ok = report::RenderTimeSeriesPng(records[0], options, &png, &error);
  } else if (records.size() == 1) {
    ok = report::RenderTrajectoryPng(scenarios[0], records[0], options, &png, &error);
  } else {
    std::vector<const sim::RunRecord*> runs;
    for (const sim::RunRecord& r : records) runs.push_back(&r);
    ok = report::RenderComparisonPng(scenarios[0], runs, options, &png, &error);
  }
  if (!ok || !report::WritePngFile(args.out, png, &error)) {
    return IoFailure(error);
  }
  std::cout << "wrote " << args.out << "\n";
  return kExitOk;
}

}  // namespace

void AddRenderCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Redraw from saved runs: one RUN.json gives its trajectory picture, several (of one "
      "scenario) a side-by-side comparison; --timeseries the speed/clearance/planner-time plot.");
  cmd->add_option("runs", args->runs, "run.json files written by `run` or `suite`")->required();
  cmd->add_option("--out,-o", args->out, "PNG file to write")->required();
  cmd->add_flag("--timeseries", args->timeseries, "Draw the time series of one run instead");
  cmd->add_option("--width", args->width_px, "Picture width in pixels (default 1600)");
  cmd->add_flag("--force", args->force, "Overwrite an existing PNG");
  cmd->add_option("--view", args->view,
                  "Zoom: the world rectangle xmin,ymin,xmax,ymax (m) to draw; default the "
                  "scenario's plot.view, else its world bounds");
  cmd->add_option("--rasterizer", args->rasterizer,
                  "What draws the geometry: builtin (default; the same bytes on every machine) "
                  "or osmesa (Mesa's off-screen OpenGL, the reference; docs/plots.md)")
      ->check(CLI::IsMember({"builtin", "osmesa"}));
  cmd->callback([args, exit_code] { *exit_code = Render(*args); });
}

}  // namespace depbench::apps
