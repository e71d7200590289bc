// `depbench merge --out DIR SHARD_DIR... [--force] [--no-png]`: the shards of one suite
// (`suite --shard K/N`) combined into one suite folder, summarised as the unsharded suite.
#include <algorithm>
#include <iostream>
#include <thread>

#include "apps/commands.h"
#include "apps/run_support.h"
#include "suites/merge.h"

namespace depbench::apps {
namespace {

struct MergeArgs {
  std::vector<std::string> shards;
  std::string out;
  bool force = false;
  bool no_png = false;
};

int RunMergeCommand(const MergeArgs& args) {
  suites::MergeOptions options;
  options.shards = args.shards;
  options.out = args.out;
  options.force = args.force;
  options.binary = BinaryVersion();
  std::string suite_name, error;
  std::size_t jobs = 0;
  switch (suites::MergeShards(options, &suite_name, &jobs, &error)) {
    case suites::MergeStatus::kBadInput:
      return BadInput(error);
    case suites::MergeStatus::kIoFailure:
      return IoFailure(error);
    case suites::MergeStatus::kOk:
      break;
  }
  std::cerr << "merge: " << args.shards.size() << " shard(s) of suite " << suite_name << ", "
            << jobs << " run(s) -> " << args.out << std::endl;
  // Shards run with the default --keep keep their trial-0 folders; a missing one only
  // costs that scenario's picture (a warning).
  const int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return WriteSuiteOutputs(args.out, suite_name, args.no_png, threads, suites::KeepRuns::kFailures);
}

}  // namespace

void AddMergeCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Combine the shard folders of one suite (depbench suite --shard K/N, K = 1..N) into DIR: "
      "copies every shard's run files and writes summary.json (the same as the unsharded "
      "suite's, timing aside), summary.md, summary.csv, pictures/ and report.html. Refuses "
      "(exit 2) shards of different suites or binaries, repeated or missing shards, unfinished "
      "shards, and a non-empty DIR without --force. Exit 3 on an I/O failure.");
  cmd->add_option("shards", args->shards, "Shard folders, all N of them, any order")->required();
  cmd->add_option("--out,-o", args->out, "Output folder")->required();
  cmd->add_flag("--force", args->force, "Replace DIR's earlier results");
  cmd->add_flag("--no-png", args->no_png, "Do not draw the comparison pictures");
  cmd->callback([args, exit_code] { *exit_code = RunMergeCommand(*args); });
}

}  // namespace depbench::apps
