// What an output depends on, as files and as one hash: the basis of `glint deps` and of the
// batch's up-to-date check. Reads the files a scene names besides its text; renders nothing.
#pragma once

#include <string>
#include <vector>

#include "glint/core/source_manager.h"
#include "glint/scene/scene.h"

namespace glint::batch {

// The files a loaded scene read, in first-read order without repeats: its scene and include
// files (the SourceManager's, except pseudo-files such as "<--set>"), then
// Scene::input_files (heightfield images, glTF).
std::vector<std::string> scene_inputs(const SourceManager& sources, const Scene& scene);

// SHA-256 (OpenSSL), as 64 lower-case hex digits, of: the glint version, the text of every
// source file (scene, includes; not the --set pseudo-files) in load order, the bytes of every
// Scene::input_files file (or a marker when it cannot be read now), the resolved parameters,
// and `settings` (what else changes the pixels: formats, pixel types, colour transforms,
// debug layers). Each piece is length-prefixed, so no two inputs hash the same text. File
// names are not hashed: a moved or renamed folder stays up to date.
std::string input_hash(const SourceManager& sources, const Scene& scene,
                       const std::string& settings);

// The SHA-256 of `bytes` as hex, for tests.
std::string sha256_hex(const std::string& bytes);

}  // namespace glint::batch
