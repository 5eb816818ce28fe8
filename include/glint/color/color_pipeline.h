// Colour management for output: turns glint's scene-linear Rec.709 pixels into display or
// colour-space encoded values with OpenColorIO. Owns one OCIO config (a file, or the embedded
// glint config built in code) and makes CPU processors from it. Does not quantise, read or
// write images, and never reads the environment: the caller passes $OCIO in.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <optional>

#include "glint/core/diagnostic.h"
#include "glint/core/file_loc.h"
#include "glint/core/image.h"

namespace glint::color {

// What the output should be encoded as: either a colour space, or a display and view.
// All empty: the config's default display and its default view. A display without a view
// takes that display's default view; a view without a display takes the default display.
// The locations are where each name was written (a scene's output block), so that an unknown
// name is reported at the string itself; kNoLoc for names from the command line.
struct OutputTransform {
  std::string colorspace;
  std::string display;
  std::string view;
  FileLoc colorspace_loc = kNoLoc;
  FileLoc display_loc = kNoLoc;
  FileLoc view_loc = kNoLoc;
};

// Where the config came from, in the order open() picks them.
enum class ConfigOrigin { explicit_path, env_ocio, embedded };

class ColorPipeline {
 public:
  // A ready CPU transform. Copies share the OCIO processor; apply is const and may be called
  // from several threads at once.
  class Processor {
   public:
    // In place on interleaved RGBA; alpha is left untouched.
    void apply_rgba(float* rgba, size_t pixel_count) const;
    // In place on interleaved RGB.
    void apply_rgb(float* rgb, size_t pixel_count) const;
    // In place on the channels named R, G and B; every other channel (A, debug layers) is left
    // untouched. Throws glint::Error if the image lacks one of R, G, B.
    void apply(FloatImage& image) const;

    // "sRGB / Standard" for a display/view, or the colour space name; for metadata and logs.
    const std::string& label() const { return m_label; }
    // The resolved (canonical) names: colorspace set, or display and view set.
    const OutputTransform& resolved() const { return m_resolved; }
    // The source colour space (the pipeline's linear_source()).
    const std::string& source() const { return m_source; }
    // The colour space the output values are in: the colour space, or the one a display/view
    // ends in ("sRGB - Display"; "raw" for the embedded config's Raw view). For the
    // oiio:ColorSpace label of the written file.
    const std::string& encoded_colorspace() const { return m_encoded; }
    // True when the output is scene-referred, not data, and linear (a colour space such as
    // ACEScg): display-referred formats (PNG, TIFF, JPEG) should not hold it.
    bool scene_linear() const { return m_scene_linear; }

   private:
    friend class ColorPipeline;
    struct Impl;
    std::shared_ptr<const Impl> m_impl;
    std::string m_label;
    std::string m_source;
    std::string m_encoded;
    bool m_scene_linear = false;
    OutputTransform m_resolved;
  };

  // Picks the config: config_path if not empty, else env_ocio (the value of $OCIO) if not
  // empty, else the embedded config. A config that cannot be used is an error (naming the file
  // and OCIO's reason, no location) in `diags`, and gives nullopt.
  static std::optional<ColorPipeline> open(const std::string& config_path,
                                           const std::string& env_ocio, Diagnostics& diags);
  // The same for tools and tests: throws glint::Error with the message.
  static ColorPipeline open(const std::string& config_path, const std::string& env_ocio);
  // The embedded glint config (see color_pipeline.cpp for its contents).
  static ColorPipeline embedded();

  // "embedded glint config" or the config file's path.
  std::string describe() const;
  ConfigOrigin origin() const { return m_origin; }

  std::vector<std::string> displays() const;
  // Throws glint::Error for an unknown display.
  std::vector<std::string> views(const std::string& display) const;
  std::vector<std::string> colorspaces() const;
  std::string default_display() const;
  std::string default_view(const std::string& display) const;

  // The colour space glint's scene-linear Rec.709 data are declared as: "Linear Rec.709
  // (sRGB)" or its alias "lin_rec709" when the config has one, else the scene_linear role.
  const std::string& linear_source() const { return m_linear_source; }
  // True when neither name exists and the scene_linear role was used instead.
  bool linear_source_from_role() const { return m_source_from_role; }

  // Validates the names and builds a CPU processor from linear_source(). An unknown name is an
  // error at its location in `output` (`unknown view "Standrd" in <config> for display "sRGB"`)
  // with a hint that names the closest match and lists the valid choices; nullopt then.
  std::optional<Processor> processor(const OutputTransform& output, Diagnostics& diags) const;
  // The same for tools and tests: throws glint::Error with message and hint joined by "; ".
  Processor processor(const OutputTransform& output) const;

  // The config as .ocio text (e.g. to hand the embedded config to oiiotool).
  std::string serialize() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> m_impl;
  ConfigOrigin m_origin = ConfigOrigin::embedded;
  std::string m_path;
  std::string m_linear_source;
  bool m_source_from_role = false;
};

// OCIO's own logger prints to stderr (e.g. validation warnings about the ASWF configs'
// inactive colour spaces). This turns it off for the whole process: for main() to call once,
// as the library itself never prints.
void silence_ocio_logging();

// The OpenColorIO library's version ("2.1.2"), for `glint --version`.
std::string ocio_version();

}  // namespace glint::color
