#include "io/metadata.h"

#include <algorithm>

namespace glint::io {

namespace {

bool is_glint_key(const std::string& key) {
  return key.rfind("glint:", 0) == 0;
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}

std::string unescaped(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      ++i;
      out += s[i] == 'n' ? '\n' : s[i];
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

Attributes attributes_for(ImageFormat format, Attributes attributes) {
  if (format != ImageFormat::tiff && format != ImageFormat::jpeg) return attributes;
  Attributes kept;
  std::string packed = kPackedHeader;
  for (auto& [key, value] : attributes) {
    if (is_glint_key(key)) {
      packed += "\n" + key + "=" + escaped(value);
    } else {
      kept.emplace_back(std::move(key), std::move(value));
    }
  }
  kept.emplace_back("ImageDescription", packed);
  return kept;
}

void unpack_attributes(Attributes& attributes) {
  const std::string header = std::string(kPackedHeader) + "\n";
  Attributes unpacked;
  for (auto it = attributes.begin(); it != attributes.end();) {
    if (it->first != "ImageDescription" || it->second.rfind(header, 0) != 0) {
      ++it;
      continue;
    }
    const std::string text = it->second.substr(header.size());
    it = attributes.erase(it);
    size_t begin = 0;
    while (begin <= text.size()) {
      const size_t end = std::min(text.find('\n', begin), text.size());
      const std::string line = text.substr(begin, end - begin);
      const size_t eq = line.find('=');
      if (eq != std::string::npos)
        unpacked.emplace_back(line.substr(0, eq), unescaped(line.substr(eq + 1)));
      begin = end + 1;
    }
  }
  for (auto& kv : unpacked) attributes.push_back(std::move(kv));
  const auto cs = std::find_if(attributes.begin(), attributes.end(),
                               [](const auto& kv) { return kv.first == "glint:colorspace"; });
  if (cs == attributes.end()) return;
  const std::string name = cs->second;
  std::erase_if(attributes, [](const auto& kv) { return kv.first == "oiio:ColorSpace"; });
  attributes.emplace_back("oiio:ColorSpace", name);
}

}  // namespace glint::io
