// The pure pieces of the protocol: the Host check, SSE framing and the parameter list.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "glint/batch/json_text.h"
#include "glint/serve/server.h"

namespace glint::serve {

bool host_allowed(const std::string& host_header, const std::string& bind, int port) {
  std::string suffix = ":";
  suffix += std::to_string(port);
  if (host_header == bind + suffix) return true;
  return bind == "127.0.0.1" && host_header == "localhost" + suffix;
}

std::string sse_message(const std::string& event, const std::string& data) {
  std::string out = "event: ";
  out += event;
  out += '\n';
  std::istringstream lines(data);
  std::string line;
  bool any = false;
  while (std::getline(lines, line)) {
    out += "data: ";
    out += line;
    out += '\n';
    any = true;
  }
  if (!any) out += "data: \n";
  out += '\n';
  return out;
}

namespace {

// A number literal as the scene would write it, or nullopt.
std::optional<double> number_of(const std::string& text) {
  if (text.empty()) return std::nullopt;
  size_t used = 0;
  try {
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// The default slider range of SPEC "Live preview": 0 to 4|v| (mirrored for a negative v),
// -1 to 1 for 0, in 1000 steps.
void add_range(nlohmann::ordered_json& p, double v) {
  const double lo = v < 0 ? 4 * v : 0;
  const double hi = v > 0 ? 4 * v : (v < 0 ? 0 : 1);
  const double min = v == 0 ? -1 : lo;
  p["min"] = min;
  p["max"] = hi;
  p["step"] = (hi - min) / 1000;
}

}  // namespace

std::string params_json(const std::map<std::string, std::string>& params,
                        const std::map<std::string, std::vector<std::string>>& choices) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& [name, value] : params) {
    nlohmann::ordered_json p;
    p["name"] = name;
    p["value"] = value;
    const auto words = choices.find(name);
    if (words != choices.end() &&
        std::find(words->second.begin(), words->second.end(), value) != words->second.end()) {
      p["kind"] = "choice";
      p["choices"] = words->second;
    } else if (const std::optional<double> v = number_of(value)) {
      p["kind"] = "number";
      add_range(p, *v);
    } else if (!value.empty() && value.front() == '[') {
      p["kind"] = "vector";
    } else {
      p["kind"] = "text";
    }
    list.push_back(std::move(p));
  }
  return batch::json_text(list);
}

}  // namespace glint::serve
