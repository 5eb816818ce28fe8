#include "glint/batch/json_text.h"

#include <utility>

#include "glint/core/utf8.h"

namespace glint::batch {

namespace {

// `j` with valid_utf8 applied to every string and key, recursively.
nlohmann::ordered_json repaired(const nlohmann::ordered_json& j) {
  if (j.is_string()) return valid_utf8(j.get_ref<const std::string&>());
  if (j.is_array()) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const auto& e : j) out.push_back(repaired(e));
    return out;
  }
  if (j.is_object()) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (const auto& [key, value] : j.items()) out[valid_utf8(key)] = repaired(value);
    return out;
  }
  return j;
}

}  // namespace

std::string json_string(std::string_view s) {
  return nlohmann::ordered_json(valid_utf8(s)).dump();
}

std::string json_text(const nlohmann::ordered_json& doc, int indent) {
  return repaired(doc).dump(indent);
}

}  // namespace glint::batch
