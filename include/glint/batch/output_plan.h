// Decides where a job's images go and how each is encoded, before any rendering: the file
// names (-o files and directories, the scene's output block, SCENE.png), the format and pixel
// type, and the colour transform with the EXR-stays-linear rule. Pure: it reads no files and
// opens no OCIO config; the caller says which -o name an existing directory.
#pragma once

#include <string>
#include <vector>

#include "glint/color/color_pipeline.h"
#include "glint/core/diagnostic.h"
#include "glint/core/file_loc.h"
#include "glint/io/image_writer.h"
#include "glint/scene/scene.h"

namespace glint::batch {

// Colour settings from the command line (names are checked later, against the config).
struct ColorSettings {
  std::string ocio_config;    // --ocio; empty: env_ocio, else the embedded config
  std::string env_ocio;       // the value of $OCIO, passed in: the library never reads it
  std::string display, view;  // --display and --view, both or neither
  std::string colorspace;     // --colorspace; excludes display and view
};

// One -o as given. `is_directory`: it ends in '/' or names an existing directory, so the
// image goes inside it under the default name.
struct RequestedOutput {
  std::string path;
  bool is_directory = false;
  int bit_depth = 0;  // this output's own (-o FILE:BITS); 0: --bit-depth, else the block's
};

// The name of a scene read from standard input (`glint render -`), in diagnostics and metadata;
// its includes resolve against the current directory and its default image is stdin.png.
inline constexpr const char* kStdinSceneName = "<stdin>";

// `-o FILE:BITS` ("b.exr:32"): the path and the bit depth, when the text after the last ':' is
// one or two digits; else the whole argument as the path and 0.
RequestedOutput split_bit_depth(const std::string& arg);

struct OutputPlan {
  std::string path;
  io::ImageFormat format = io::ImageFormat::unknown;
  io::PixelType type = io::PixelType::uint8;
  // EXR written scene-linear, without a transform; otherwise `transform` applies, with the
  // locations of the scene's names when they came from its output block.
  bool linear = false;
  color::OutputTransform transform;
  FileLoc loc = kNoLoc;  // the scene's `file` value when the path came from there
};

// The rules:
//   - no -o: the output block's `file` relative to the scene file's directory, else SCENE.png
//     (the scene file's stem) in the current directory;
//   - -o FILE as given; -o DIR/ gets the output block's file name, else SCENE.png;
//   - bit depth: the output's own (-o FILE:BITS), else `bit_depth` (--bit-depth) if not 0,
//     else the block's, else the format's default; a format that cannot store it is an error
//     (at the block's bit_depth when it came from there);
//   - an unknown extension is an error;
//   - PNG, TIFF and JPEG get --display/--view or --colorspace, else the block's names;
//   - EXR stays scene-linear unless a colour space is asked for (--colorspace, else the
//     block's unless --display/--view replace the block's names); a display and view, from
//     the block or the command line, never apply to EXR.
// Every error goes to `diags` (no location for command-line input); the plans of the valid
// outputs are returned either way, in -o order.
std::vector<OutputPlan> plan_outputs(const std::string& scene_path, const OutputSettings& scene,
                                     const std::vector<RequestedOutput>& requested, int bit_depth,
                                     const ColorSettings& color, Diagnostics& diags);

}  // namespace glint::batch
