#include "suites/merge.h"

#include <charconv>
#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "planners/error.h"
#include "report/atomic_file.h"
#include "report/json_text.h"
#include "sim/strict_yaml.h"
#include "suites/runner.h"

namespace depbench::suites {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using planners::Fail;

MergeStatus Refuse(std::string* error, std::string message) {
  Fail(error, std::move(message));
  return MergeStatus::kBadInput;
}

// Fingerprints and shard records are small; 16 MiB bounds a hostile file.
constexpr std::size_t kMaxRecordBytes = 16u * 1024u * 1024u;

// A shard's own files, rewritten from the merged runs, never copied.
bool IsDerived(const fs::path& top) {
  static const std::set<std::string> kDerived = {"shard.json", "summary.json", "summary.md",
                                                 "summary.csv", "report.html", "pictures"};
  return kDerived.count(top.string()) > 0;
}

bool WholeNumber(const std::string& s, int* out) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  std::from_chars(s.data(), s.data() + s.size(), *out);
  return true;
}

struct ShardRecord {
  ShardSpec spec;
  std::size_t jobs = 0;
  bool complete = false;
};

bool ReadShardRecord(const std::string& dir, ShardRecord* r, std::string* error) {
  const std::string path = (fs::path(dir) / "shard.json").string();
  std::string text;
  if (!sim::yaml::ReadFile(path, kMaxRecordBytes, "shard record", &text, error)) return false;
  json j;
  if (!report::ParseJsonText(path, text, &j, error)) return false;
  try {
    r->spec.index = j.at("shard").get<int>();
    r->spec.count = j.at("of").get<int>();
    r->jobs = j.at("jobs").get<std::size_t>();
    r->complete = j.at("complete").get<bool>();
  } catch (const json::exception& e) {
    return Fail(error, path + ": not a shard record (" + e.what() + ")");
  }
  if (r->spec.count < 1 || r->spec.count > kMaxShards || r->spec.index < 1 ||
      r->spec.index > r->spec.count) {
    return Fail(error, path + ": not a shard record (shard " + std::to_string(r->spec.index) +
                           " of " + std::to_string(r->spec.count) + ")");
  }
  return true;
}

std::string Name(const ShardSpec& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

bool SameBytes(const fs::path& a, const fs::path& b) {
  std::string x, y;
  return report::ReadFile(a.string(), &x, nullptr) && report::ReadFile(b.string(), &y, nullptr) &&
         x == y;
}

// True when `inner` is `outer` or lies inside it (both made absolute, links resolved as far as
// they exist).
bool Within(const fs::path& inner, const fs::path& outer) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(inner, ec), ec);
  const fs::path b = fs::weakly_canonical(fs::absolute(outer, ec), ec);
  auto ia = a.begin();
  for (auto ib = b.begin(); ib != b.end(); ++ib, ++ia) {
    if (ib->empty()) continue;  // a trailing separator
    if (ia == a.end() || *ia != *ib) return false;
  }
  return true;
}

}  // namespace

bool ParseShard(const std::string& text, ShardSpec* out, std::string* error) {
  const std::size_t slash = text.find('/');
  ShardSpec s;
  const bool ok = slash != std::string::npos && WholeNumber(text.substr(0, slash), &s.index) &&
                  WholeNumber(text.substr(slash + 1), &s.count) && s.count >= 1 &&
                  s.count <= kMaxShards && s.index >= 1 && s.index <= s.count;
  if (!ok) {
    return Fail(error, "--shard: must be K/N with whole numbers 1 <= K <= N <= " +
                           std::to_string(kMaxShards) + " (shards are numbered from 1), got '" +
                           sim::yaml::Escape(text) + "'");
  }
  *out = s;
  return true;
}

bool WriteShardRecord(const std::string& dir, const ShardSpec& shard, std::size_t jobs,
                      bool complete, std::string* error) {
  const json j = {{"shard", shard.index}, {"of", shard.count}, {"jobs", jobs},
                  {"complete", complete}};
  return report::WriteFileAtomic((fs::path(dir) / "shard.json").string(), j.dump(2) + "\n", error);
}

bool HasShardRecord(const std::string& dir) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(fs::path(dir) / "shard.json", ec));
}

bool CheckShardRecord(const std::string& dir, const ShardSpec* shard, std::string* error) {
  const bool has = HasShardRecord(dir);
  if (!shard) {
    if (!has) return true;
    ShardRecord r;
    if (!ReadShardRecord(dir, &r, error)) return false;
    return Fail(error, dir + ": --resume: the folder holds shard " + Name(r.spec) +
                           " of the suite; resume it with --shard " + Name(r.spec) +
                           ", or combine the shards with depbench merge");
  }
  if (!has) {
    return Fail(error, dir + ": --resume --shard " + Name(*shard) +
                           ": the folder holds no shard (no shard.json); resume it without "
                           "--shard, or use --force to start the shard again");
  }
  ShardRecord r;
  if (!ReadShardRecord(dir, &r, error)) return false;
  if (r.spec.index != shard->index || r.spec.count != shard->count) {
    return Fail(error, dir + ": --resume --shard " + Name(*shard) + ": the folder holds shard " +
                           Name(r.spec) + "; resume it with --shard " + Name(r.spec));
  }
  return true;
}

bool FingerprintJobs(const std::string& fingerprint, std::size_t* jobs, std::string* suite_name,
                     std::string* error) {
  try {
    const json j = json::parse(fingerprint);
    const json& s = j.at("suite");
    std::size_t trials = 0;
    for (const json& e : s.at("scenarios")) trials += e.at("trials").get<std::size_t>();
    *jobs = trials * s.at("planners").size();
    *suite_name = s.at("name").get<std::string>();
  } catch (const json::exception& e) {
    return Fail(error, std::string("not a suite fingerprint (") + e.what() + ")");
  }
  return true;
}

MergeStatus MergeShards(const MergeOptions& options, std::string* suite_name, std::size_t* jobs,
                        std::string* error) {
  if (options.shards.empty()) return Refuse(error, "merge: no shard folders given");
  std::error_code ec;
  std::string fingerprint, first;
  std::size_t total = 0;
  std::map<int, std::string> by_index;  // K -> its folder
  int count = 0;
  for (const std::string& dir : options.shards) {
    if (!fs::is_directory(fs::symlink_status(dir, ec)) && !fs::is_directory(dir, ec)) {
      return Refuse(error, dir + ": not a folder");
    }
    const fs::path fp = fs::path(dir) / "fingerprint.json";
    if (!HasShardRecord(dir) || !fs::exists(fs::symlink_status(fp, ec))) {
      return Refuse(error, dir + ": not a shard folder (no shard.json or fingerprint.json); "
                                 "shards are written by depbench suite --shard K/N");
    }
    if (!CheckNoSymlinks(dir, error)) return MergeStatus::kBadInput;
    std::string text;
    if (!sim::yaml::ReadFile(fp.string(), kMaxRecordBytes, "fingerprint", &text, error)) {
      return MergeStatus::kBadInput;
    }
    ShardRecord r;
    if (!ReadShardRecord(dir, &r, error)) return MergeStatus::kBadInput;
    if (fingerprint.empty()) {
      fingerprint = text;
      first = dir;
      std::string why;
      if (!FingerprintJobs(text, &total, suite_name, &why)) {
        return Refuse(error, fp.string() + ": " + why);
      }
      const json parsed = json::parse(text);  // FingerprintJobs parsed it already
      const bool named = parsed.contains("binary") && parsed["binary"].is_string();
      const std::string binary = named ? parsed["binary"].get<std::string>() : "";
      if (binary != options.binary) {
        return Refuse(error, dir + ": the shard was run by '" + binary + "', this is '" +
                                 options.binary + "': merge with the binary that ran the "
                                 "shards (same binary = same summary bytes)");
      }
      count = r.spec.count;
    } else {
      std::string change;
      if (FingerprintDifference(fingerprint, text, &change)) {
        return Refuse(error, dir + ": a different suite or binary than " + first + ": " + change +
                                 "; merge only the shards of one suite run");
      }
    }
    if (r.spec.count != count) {
      return Refuse(error, dir + ": shard " + Name(r.spec) + ", but " + first + " is one of " +
                               std::to_string(count) + "; merge the shards of one split");
    }
    if (!by_index.emplace(r.spec.index, dir).second) {
      return Refuse(error, dir + ": shard " + Name(r.spec) + " again (also " +
                               by_index[r.spec.index] + "): overlapping shards");
    }
    if (!r.complete) {
      return Refuse(error, dir + ": shard " + Name(r.spec) + " did not finish; resume it with "
                               "depbench suite SUITE.yaml --shard " + Name(r.spec) +
                               " --resume --out " + dir);
    }
    const std::size_t share = ShardJobCount(total, r.spec.index - 1, r.spec.count);
    if (r.jobs != share) {
      return Refuse(error, dir + ": shard " + Name(r.spec) + " records " +
                               std::to_string(r.jobs) + " runs, its share of the suite's " +
                               std::to_string(total) + " is " + std::to_string(share));
    }
  }
  std::string missing;
  int n_missing = 0;
  for (int k = 1; k <= count; ++k) {
    if (by_index.count(k)) continue;
    if (++n_missing <= 5) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  if (n_missing > 0) {
    return Refuse(error, "merge: missing shard" + std::string(n_missing > 1 ? "s " : " ") + missing +
                             (n_missing > 5 ? " and " + std::to_string(n_missing - 5) + " more" : "") +
                             " of " + std::to_string(count) + "; give every shard of the split");
  }

  // Every file to copy, from the shards in K order; a path two shards share must have the
  // same bytes in both. All checked before the first copy.
  std::map<fs::path, fs::path> sources;  // relative path -> its first shard's file
  for (const auto& [k, dir] : by_index) {
    const fs::path root(dir);
    for (auto it = fs::recursive_directory_iterator(root, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      const fs::path rel = fs::relative(it->path(), root, ec);
      if (IsDerived(*rel.begin()) || rel == "fingerprint.json") {
        if (it->is_directory(ec)) it.disable_recursion_pending();
        continue;
      }
      // A killed run's temporary was never renamed: nothing refers to it.
      if (!it->is_regular_file(ec) ||
          it->path().filename().string().find(".tmp.") != std::string::npos) {
        continue;
      }
      const auto [at, added] = sources.emplace(rel, it->path());
      if (!added && !SameBytes(at->second, it->path())) {
        return Refuse(error, it->path().string() + ": " + at->second.string() +
                                 " holds the same file with other contents; the shards overlap");
      }
    }
    if (ec) {
      Fail(error, dir + ": cannot list: " + ec.message());
      return MergeStatus::kIoFailure;
    }
  }

  const fs::path out(options.out);
  for (const std::string& dir : options.shards) {
    if (Within(out, dir) || Within(dir, out)) {
      return Refuse(error, options.out + ": is, holds or lies inside the shard folder " + dir +
                               "; merge into another --out");
    }
  }
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    return Refuse(error, options.out + ": exists and is not a folder");
  }
  if (fs::exists(out, ec) && !fs::is_empty(out, ec)) {
    if (!options.force) {
      return Refuse(error, options.out + ": folder is not empty; pass --force to replace its "
                                         "results, or choose another --out");
    }
    // Everything a merge writes, and the suite's outputs; links removed, never followed.
    std::set<std::string> names = {"runs", "pictures", "summary.json", "summary.md",
                                   "summary.csv", "report.html", "fingerprint.json", "shard.json"};
    for (const auto& [rel, src] : sources) names.insert(rel.begin()->string());
    for (const std::string& name : names) fs::remove_all(out / name, ec);
    if (!CheckNoSymlinks(options.out, error)) return MergeStatus::kBadInput;
  }
  fs::create_directories(out, ec);
  if (!fs::is_directory(out, ec)) {
    Fail(error, "cannot create " + options.out + (ec ? ": " + ec.message() : ""));
    return MergeStatus::kIoFailure;
  }
  for (const auto& [rel, src] : sources) {
    const fs::path dst = out / rel;
    fs::create_directories(dst.parent_path(), ec);
    if (!fs::copy_file(src, dst, fs::copy_options::overwrite_existing, ec)) {
      Fail(error, "cannot copy " + src.string() + " to " + dst.string() + ": " + ec.message());
      return MergeStatus::kIoFailure;
    }
  }
  if (!WriteFingerprint(options.out, fingerprint, error)) return MergeStatus::kIoFailure;
  *jobs = total;
  return MergeStatus::kOk;
}

}  // namespace depbench::suites
