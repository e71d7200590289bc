#include "planners/config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "planners/error.h"

namespace depbench::planners {
namespace {

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = (a[i - 1] == b[j - 1]) ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + cost});
      diag = up;
    }
  }
  return row[b.size()];
}

// Shortest text that reads back to the same double ("0.35", "100", "1e-05").
std::string Number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace

std::string NearestName(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = word.size() / 3 + 1;  // at most a third of the letters may differ
  for (const std::string& c : candidates) {
    const std::size_t d = EditDistance(word, c);
    if (d < best_d) {  // ties keep the earlier candidate
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::string FormatValue(const ParamValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) {
    if (std::isnan(*d)) return ".nan";
    if (std::isinf(*d)) return *d > 0 ? ".inf" : "-.inf";
    return Number(*d);
  }
  return std::get<std::string>(value);
}

std::string DescribeAllowed(const FieldInfo& f) {
  const std::string unit = *f.unit ? std::string(" ") + f.unit : "";
  switch (f.type) {
    case FieldType::kBool: return "true or false";
    case FieldType::kInt:
      return "an integer in [" + Number(f.min) + ", " + Number(f.max) + "]" + unit;
    case FieldType::kDouble:
      return "a number in [" + Number(f.min) + ", " + Number(f.max) + "]" + unit;
    case FieldType::kEnum: {
      std::string s = "one of: ";
      for (std::size_t i = 0; i < f.choices.size(); ++i) s += (i ? ", " : "") + std::string(f.choices[i]);
      return s;
    }
  }
  return "";
}

bool CheckValue(const FieldInfo& f, const ParamValue& value, ParamValue* out, std::string* error) {
  const std::string got = ", got " + FormatValue(value);
  const std::string allowed = "must be " + DescribeAllowed(f);
  switch (f.type) {
    case FieldType::kBool:
      if (!std::holds_alternative<bool>(value)) return Fail(error, allowed + got);
      *out = value;
      return true;
    case FieldType::kInt: {
      const auto* i = std::get_if<std::int64_t>(&value);
      if (!i || static_cast<double>(*i) < f.min || static_cast<double>(*i) > f.max) {
        return Fail(error, allowed + got);
      }
      *out = value;
      return true;
    }
    case FieldType::kDouble: {
      double v = 0.0;
      if (const auto* i = std::get_if<std::int64_t>(&value)) {
        v = static_cast<double>(*i);
      } else if (const double* d = std::get_if<double>(&value)) {
        v = *d;
      } else {
        return Fail(error, allowed + got);
      }
      if (!std::isfinite(v) || v < f.min || v > f.max) return Fail(error, allowed + got);
      *out = v;
      return true;
    }
    case FieldType::kEnum: {
      const auto* s = std::get_if<std::string>(&value);
      if (!s || std::find(f.choices.begin(), f.choices.end(), *s) == f.choices.end()) {
        return Fail(error, allowed + got);
      }
      *out = value;
      return true;
    }
  }
  return Fail(error, allowed + got);
}

std::string ParamsMarkdown(const PlannerConfig& config) {
  std::string out = "| parameter | default | unit | allowed | source | what |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < config.field_count(); ++i) {
    const FieldInfo& f = config.field(i);
    out += "| `" + std::string(f.name) + "` | " + FormatValue(config.Get(i)) + " | " +
           (*f.unit ? f.unit : "-") + " | " + DescribeAllowed(f) + " | " +
           (f.source == FieldSource::kPaper ? "paper" : "ours") + " | " + f.doc + " |\n";
  }
  return out;
}

int PlannerConfig::FindField(std::string_view name) const {
  for (std::size_t i = 0; i < field_count(); ++i) {
    if (name == field(i).name) return static_cast<int>(i);
  }
  return -1;
}

bool PlannerConfig::Set(std::string_view name, const ParamValue& value, std::string* error) {
  const int i = FindField(name);
  if (i < 0) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < field_count(); ++k) names.emplace_back(field(k).name);
    std::string why = "unknown parameter '" + std::string(name) + "'";
    const std::string near = NearestName(name, names);
    if (!near.empty()) why += " (did you mean '" + near + "'?)";
    return Fail(error, why);
  }
  ParamValue stored;
  if (!CheckValue(field(static_cast<std::size_t>(i)), value, &stored, error)) return false;
  SetStored(static_cast<std::size_t>(i), stored);
  return true;
}

bool ApplyParams(PlannerConfig& config, const ParamMap& params, std::string* error) {
  std::unique_ptr<PlannerConfig> next = config.Clone();
  for (const auto& [name, value] : params) {
    std::string why;
    if (!next->Set(name, value, &why)) {
      return Fail(error, (why.rfind("unknown parameter", 0) == 0 ? "" : name + ": ") + why);
    }
  }
  // Copy back field by field: all or nothing.
  for (std::size_t i = 0; i < config.field_count(); ++i) {
    if (!config.Set(config.field(i).name, next->Get(i), error)) return false;
  }
  return true;
}

ParamMap ReadParams(const PlannerConfig& config) {
  ParamMap out;
  for (std::size_t i = 0; i < config.field_count(); ++i) out[config.field(i).name] = config.Get(i);
  return out;
}

}  // namespace depbench::planners
