// The file under a glTF document: read whole (up to kMaxGltfFileBytes), and for a GLB its
// container (glTF 2.0 §4.4: header, JSON chunk, optional BIN chunk) checked in glint's words
// before the parser sees it. Does not parse JSON.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace glint::io::gltf {

// Reads all of `path`; false with the reason in `why` (errno's text, or its size).
bool read_file(const std::string& path, std::vector<unsigned char>& bytes, std::string& why);

// True when `bytes` start with the GLB magic "glTF".
bool is_glb(const std::vector<unsigned char>& bytes);

// The container checks of a GLB in `b`. Returns the length the header declares (what the
// parser may read), or 0 with the reason in `why`.
size_t check_glb(const std::vector<unsigned char>& b, std::string& why);

}  // namespace glint::io::gltf
