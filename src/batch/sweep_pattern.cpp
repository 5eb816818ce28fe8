// Sweep output patterns (SPEC section 17): `{NAME}`, `{scene}`, `{#}` and `####` placeholders,
// the file text of a value, the default pattern, and every frame's path, checked for
// collisions before anything is rendered.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "batch/sweep_text.h"
#include "glint/batch/sweep.h"

namespace glint::batch {

namespace fs = std::filesystem;

namespace {

// A parsed output pattern: literal text and placeholders.
struct PatternPart {
  enum class Kind { literal, param, scene, index } kind = Kind::literal;
  std::string text;  // literal
  size_t param = 0;  // param
  int width = 0;     // index: minimum digits (0: the width of the largest index)
};

std::optional<std::vector<PatternPart>> parse_pattern(std::string_view pattern,
                                                      const TextLocator& at,
                                                      const std::vector<SweepParam>& params,
                                                      Diagnostics& diags) {
  auto loc = [&](size_t offset, size_t length) { return at(offset, std::max<size_t>(length, 1)); };
  std::vector<PatternPart> parts;
  auto literal = [&](char c) {
    if (parts.empty() || parts.back().kind != PatternPart::Kind::literal) parts.push_back({});
    parts.back().text += c;
  };
  bool ok = true;
  for (size_t i = 0; i < pattern.size(); ++i) {
    char c = pattern[i];
    if (c == '{' && i + 1 < pattern.size() && pattern[i + 1] == '{') {
      literal('{');
      ++i;
    } else if (c == '}' && i + 1 < pattern.size() && pattern[i + 1] == '}') {
      literal('}');
      ++i;
    } else if (c == '}') {
      diags.error(loc(i, 1), "unmatched '}' in the output pattern", "write }} for a '}'");
      ok = false;
    } else if (c == '#') {
      size_t j = i;
      while (j < pattern.size() && pattern[j] == '#') ++j;
      parts.push_back({PatternPart::Kind::index, {}, 0, int(j - i)});
      i = j - 1;
    } else if (c == '{') {
      size_t close = pattern.find('}', i);
      if (close == std::string_view::npos) {
        diags.error(loc(i, 1), "unclosed '{' in the output pattern",
                    "placeholders look like {shininess}; write {{ for a '{'");
        ok = false;
        break;
      }
      std::string name(pattern.substr(i + 1, close - i - 1));
      const FileLoc where = loc(i, close - i + 1);
      auto param = std::find_if(params.begin(), params.end(),
                                [&](const SweepParam& p) { return p.name == name; });
      if (name == "#") {
        parts.push_back({PatternPart::Kind::index, {}, 0, 0});
      } else if (name == "scene" && param != params.end()) {
        diags.error(where, "{scene} is ambiguous: a swept parameter is named \"scene\" too",
                    "rename the parameter, or write the scene's name out");
        ok = false;
      } else if (name == "scene") {
        parts.push_back({PatternPart::Kind::scene, {}, 0, 0});
      } else if (param != params.end()) {
        parts.push_back({PatternPart::Kind::param, {}, size_t(param - params.begin()), 0});
      } else {
        std::vector<std::string> candidates = {"#", "scene"};
        for (const SweepParam& p : params) candidates.push_back(p.name);
        std::string best = closest_match(name, candidates);
        std::string all;
        for (const std::string& cand : candidates) all += (all.empty() ? "{" : ", {") + cand + "}";
        diags.error(where, fmt::format("unknown placeholder {{{}}} in the output pattern", name),
                    best.empty() ? fmt::format("the placeholders are {}", all)
                                 : fmt::format("did you mean {{{}}}?", best));
        ok = false;
      }
      i = close;
    } else {
      literal(c);
    }
  }
  if (!ok) return std::nullopt;
  return parts;
}

size_t digit_count(size_t n) {
  size_t d = 1;
  while (n >= 10) n /= 10, ++d;
  return d;
}

}  // namespace

std::string file_text(const SweepValue& value) {
  switch (value.kind) {
    case SweepValueKind::number:
      return value.text;
    case SweepValueKind::vector: {
      std::string out;
      for (size_t i = 0; i < value.element_texts.size(); ++i) {
        if (i > 0) out += '_';
        out += value.element_texts[i];
      }
      return out;
    }
    case SweepValueKind::name:
    case SweepValueKind::string:
      break;
  }
  return value.label;
}

std::string default_sweep_pattern(const std::string& scene_path, const std::string& output_file) {
  auto escaped = [](const std::string& s) {
    std::string out;
    for (char c : s) {
      if (c == '{' || c == '}') out += c;
      out += c;
    }
    return out;
  };
  if (output_file.empty()) return escaped(fs::path(scene_path).stem().string()) + "_{#}.png";
  fs::path out = fs::path(output_file);
  if (out.is_relative()) out = fs::path(scene_path).parent_path() / out;
  fs::path named = out.parent_path() / (out.stem().string() + "\x01" + out.extension().string());
  std::string text = escaped(named.string());
  return text.replace(text.find('\x01'), 1, "_{#}");
}

std::vector<std::string> sweep_output_paths(std::string_view pattern, FileLoc first,
                                            const std::string& scene_path,
                                            const std::vector<SweepParam>& params,
                                            const std::vector<SweepFrame>& frames,
                                            Diagnostics& diags) {
  return sweep_output_paths(pattern, locate_from(first), scene_path, params, frames, diags);
}

std::vector<std::string> sweep_output_paths(std::string_view pattern, const TextLocator& at,
                                            const std::string& scene_path,
                                            const std::vector<SweepParam>& params,
                                            const std::vector<SweepFrame>& frames,
                                            Diagnostics& diags) {
  std::optional<std::vector<PatternPart>> parts = parse_pattern(pattern, at, params, diags);
  if (!parts) return {};
  bool ok = true;
  std::set<size_t> used;
  for (const PatternPart& part : *parts) {
    if (part.kind == PatternPart::Kind::param) used.insert(part.param);
  }
  for (size_t k : used) {
    for (const SweepValue& v : params[k].values) {
      std::string text = file_text(v);
      const bool dots = text == "." || text == "..";
      if (text.empty() || dots ||
          text.find_first_of(std::string_view("/\0", 2)) != std::string::npos) {
        diags.error(
            v.loc,
            fmt::format("value {} of \"{}\" cannot go into a file name{}", v.text, params[k].name,
                        text.empty() ? ": it is empty"
                        : dots       ? ": it names a folder"
                                     : ": it has '/'"),
            "use {#} in the output pattern instead of this parameter");
        ok = false;
        break;
      }
    }
  }
  if (!ok) return {};
  std::string stem = fs::path(scene_path).stem().string();
  size_t index_width = digit_count(frames.empty() ? 0 : frames.size() - 1);
  std::vector<std::string> paths;
  std::map<std::string, size_t> first_frame;  // normalised path -> first frame writing it
  size_t collisions = 0;
  std::pair<size_t, size_t> first_collision;
  for (const SweepFrame& frame : frames) {
    std::string path;
    for (const PatternPart& part : *parts) {
      switch (part.kind) {
        case PatternPart::Kind::literal:
          path += part.text;
          break;
        case PatternPart::Kind::scene:
          path += stem;
          break;
        case PatternPart::Kind::param:
          path += file_text(params[part.param].values[frame.choice[part.param]]);
          break;
        case PatternPart::Kind::index: {
          std::string digits = std::to_string(frame.index);
          size_t width = part.width > 0 ? size_t(part.width) : index_width;
          if (digits.size() < width) path.append(width - digits.size(), '0');
          path += digits;
          break;
        }
      }
    }
    std::string key = fs::path(path).lexically_normal().string();
    auto [it, fresh] = first_frame.emplace(key, frame.index);
    if (!fresh) {
      if (collisions == 0) first_collision = {it->second, frame.index};
      ++collisions;
    }
    paths.push_back(std::move(path));
  }
  if (collisions > 0) {
    std::string hint = params.empty()
                           ? std::string("put {#} in the output pattern")
                           : fmt::format(
                                 "put {{#}} or a swept parameter such as {{{}}} in the output "
                                 "pattern",
                                 params[0].name);
    diags.error(
        at(0, std::max<size_t>(pattern.size(), 1)),
        fmt::format("frames {} and {} would both write \"{}\"{}", first_collision.first,
                    first_collision.second, paths[first_collision.second],
                    collisions > 1
                        ? fmt::format(" ({} frames repeat an earlier frame's file)", collisions)
                        : std::string()),
        hint);
    return {};
  }
  return paths;
}

}  // namespace glint::batch
