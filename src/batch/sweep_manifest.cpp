// The manifests of a sweep (batch/sweep.h): CSV and JSON, each frame's index, file and the
// exact value of every swept parameter.
#include <fmt/format.h>

#include <string>
#include <string_view>
#include <vector>

#include "batch/sweep_text.h"
#include "glint/batch/json_text.h"
#include "glint/batch/sweep.h"

namespace glint::batch {

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

std::string json_value(const SweepValue& v) {
  switch (v.kind) {
    case SweepValueKind::number:
      return v.unit.empty() ? shortest(v.numbers[0]) : json_string(v.text);
    case SweepValueKind::vector: {
      std::string out = "[";
      for (size_t i = 0; i < v.numbers.size(); ++i) {
        if (i > 0) out += ", ";
        out += shortest(v.numbers[i]);
      }
      return out + "]";
    }
    case SweepValueKind::name:
    case SweepValueKind::string:
      break;
  }
  return json_string(v.label);
}

std::string csv_field(const std::string& s) {
  bool quote = s.find_first_of(",\"\r\n") != std::string::npos ||
               (!s.empty() && (is_blank(s.front()) || is_blank(s.back())));
  if (!quote) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string manifest_csv(const std::vector<SweepParam>& params,
                         const std::vector<SweepFrame>& frames,
                         const std::vector<std::string>& files) {
  std::string out = "index,file";
  for (const SweepParam& p : params) {
    out += ',';
    out += csv_field(p.name);
  }
  out += '\n';
  for (const SweepFrame& f : frames) {
    out += std::to_string(f.index);
    out += ',';
    out += csv_field(f.index < files.size() ? files[f.index] : "");
    for (size_t k = 0; k < params.size(); ++k) {
      out += ',';
      out += csv_field(params[k].values[f.choice[k]].text);
    }
    out += '\n';
  }
  return out;
}

std::string manifest_json(const std::string& scene_path, SweepMode mode,
                          const std::vector<SweepParam>& params,
                          const std::vector<SweepFrame>& frames,
                          const std::vector<std::string>& files) {
  std::string out = "{\n  \"scene\": " + json_string(scene_path) + ",\n";
  out += std::string("  \"mode\": \"") + (mode == SweepMode::zip ? "zip" : "grid") + "\",\n";
  out += "  \"params\": [";
  for (size_t k = 0; k < params.size(); ++k) {
    out += (k > 0 ? ", " : "") + json_string(params[k].name);
  }
  out += "],\n  \"frames\": [";
  for (size_t i = 0; i < frames.size(); ++i) {
    const SweepFrame& f = frames[i];
    out += i > 0 ? ",\n    " : "\n    ";
    out += fmt::format("{{\"index\": {}, \"file\": {}, \"values\": {{", f.index,
                       json_string(f.index < files.size() ? files[f.index] : ""));
    for (size_t k = 0; k < params.size(); ++k) {
      out += (k > 0 ? ", " : "") + json_string(params[k].name) + ": " +
             json_value(params[k].values[f.choice[k]]);
    }
    out += "}}";
  }
  out += frames.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace glint::batch
