// Turns a parsed document into the immutable Scene: checks every key's type, arity and range,
// resolves parameters (with --set overrides) and material names, bakes transforms and
// tessellates geometry through geom/. Reports every mistake it finds, not only the first, and
// warns about input that has no effect (an unused parameter, a key that changes nothing where
// it stands). One builder file per block (src/scene/blocks.h), all reading their entries
// through one reader (src/scene/entry_reader.h). Does not read scene files or parse scene text
// (parse/ does), apart from lexing override values as values, parsing heightfield expressions
// (scene/expression.h) and reading heightfield images (through io/image_reader.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/ast.h"
#include "glint/scene/scene.h"

namespace glint::scene {

// `--set NAME=VALUE` from the command line; the value text is lexed as a scene value.
struct ParamOverride {
  std::string name;
  std::string value_text;
};

// Work budgets of one load, each checked before the work it bounds (format/SPEC.md §13, Limits).
// The defaults let `glint check` of any input finish in seconds and in bounded memory; each
// error that reports an excess names the LoadOptions field's command-line flag.
//
// Files one scene may read, itself and its includes (a fan-out of 2 per file, 16 deep, would
// be 65535 files).
inline constexpr size_t kMaxIncludeFiles = 1024;
// Bytes of scene text over all those files together: one file's own limit.
inline constexpr size_t kMaxTotalSourceBytes = size_t(16) << 20;
// Heightfield expression nodes times grid vertices evaluated, over the whole scene: a few
// seconds at ~10 ns a node (an 11-node expression at subdiv 4096 is 1.8e8; a 40 KB one would
// be ~10^11).
inline constexpr uint64_t kMaxExpressionWork = uint64_t(1) << 29;

// Largest image side accepted: keeps width * height * samples * channels far from overflow
// and catches typos such as `size 80000 600`.
inline constexpr int kMaxImageSize = 16384;
// Largest heightfield image side: one vertex per pixel, so 4096² is 16M vertices and 33M
// triangles (~1 GB of mesh), the same bound as a plane's grid.
inline constexpr int kMaxHeightfieldImageSize = 4096;
static_assert(int64_t(kMaxHeightfieldImageSize) * kMaxHeightfieldImageSize < (int64_t(1) << 32),
              "heightfield vertex indices are uint32_t");
// Memory budget of one frame, checked before anything is tessellated or rendered (a scene
// that passes `glint check` must not run out of memory on a 24 GB machine):
// samples per frame (8 bytes of visibility each: 16384² at 1 sample, 4096² at 16 is 2 GiB),
inline constexpr uint64_t kMaxFrameSamples = uint64_t(1) << 28;
// triangles of one procedural mesh (a plane 4096 is exactly this; ~100 bytes each to render),
inline constexpr uint64_t kMaxMeshTriangles = uint64_t(1) << 25;
// and triangles of all objects together (instances of one mesh count each time); counted
// from the primitives' parameters before anything is tessellated.
inline constexpr uint64_t kMaxFrameTriangles = uint64_t(1) << 27;
// Largest user mesh accepted inline: bigger meshes belong in a glTF file.
inline constexpr size_t kMaxInlineMeshVertices = size_t(1) << 22;

struct LoadOptions {
  std::vector<ParamOverride> overrides;
  // Folders searched, in order, for an include that is not next to the including file. The
  // CLI fills it from -I DIR flags, then GLINT_PATH (colon-separated); the library reads no
  // environment.
  std::vector<std::string> include_dirs;
  // Budgets (the constants above are the defaults); each comment names the CLI flag.
  size_t max_include_files = kMaxIncludeFiles;        // --max-includes N
  size_t max_source_bytes = kMaxTotalSourceBytes;     // --max-source-bytes N
  uint64_t max_expression_work = kMaxExpressionWork;  // --max-expression-work N
  uint64_t max_frame_triangles = kMaxFrameTriangles;  // --max-triangles N
  // False for `glint check` and `glint deps`: every geometry is validated and its triangles
  // counted against the budgets, every error a render would report is reported (heightfield
  // heights are evaluated and image heights read, glTF files loaded and imported), but no
  // procedural, heightfield or inline mesh is made: such objects share one empty mesh. A check
  // then takes memory for the scene's text, not for its up to kMaxFrameTriangles triangles.
  bool make_meshes = true;
  // Lets the output block's `file` name a path outside the scene file's folder
  // (--allow-outside). Reads (includes, images) are never confined.
  bool allow_outside = false;
};

// Builds the scene of `doc`. Returns nullopt when `diags` has errors (including ones that
// were already there). Scene::source_path is the name of doc.file in `sources`.
std::optional<Scene> build(const ast::Document& doc, const LoadOptions& options,
                           SourceManager& sources, Diagnostics& diags);

}  // namespace glint::scene
