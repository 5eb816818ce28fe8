// Contact sheets: a grid of frames, each with its label lines under it, and optional column
// and row headings, drawn with OpenImageIO's text renderer and a named font file. Works on
// display-encoded pixels (after the OCIO transform), so a frame that fits its cell is pasted
// unchanged and quantises in the sheet exactly as in its own 8-bit file. Does not colour-
// convert, and does not know sweeps (batch/sweep.h makes the labels).
//
// Layout, in pixels: `padding` around everything and between cells. Every cell is as wide as
// the widest thumbnail or label line and as tall as the tallest thumbnail plus one line per
// label line; a thumbnail sits at its cell's top-left corner with its lines under it. Column
// headings form a row above the cells, row headings a column to their left. Text is drawn
// left-aligned on a baseline `font_size` pixels below the top of its line.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/image.h"

namespace glint::io {

// OIIO has no usable default font on Debian (it looks for DroidSans, cour, FreeMono): name
// one. DejaVu Sans comes with fonts-dejavu-core, which scripts/install-deps.sh installs.
inline constexpr const char* kContactSheetFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
// Largest sheet side: a 16384² RGB float sheet is 3 GiB before it is written; beyond that the
// thumbnails should be smaller.
inline constexpr int kMaxContactSheetSize = 16384;

struct ContactSheetOptions {
  int columns = 0;  // 0: ceil(sqrt(frames))
  // Frames larger than this are scaled down to fit (aspect kept); smaller ones are not scaled.
  int max_thumbnail_width = 320;
  int max_thumbnail_height = 240;
  int padding = 4;
  int font_size = 14;    // pixels
  int line_height = 18;  // pixels per label line; at least font_size
  std::string font_path = kContactSheetFont;
  std::array<float, 3> background = {0.12f, 0.12f, 0.12f};  // display-encoded RGB
  std::array<float, 3> text_color = {0.9f, 0.9f, 0.9f};
  // Grids of two parameters: one heading per column and per row (both empty otherwise).
  std::vector<std::string> column_headings, row_headings;
};

struct ContactSheetCell {
  FloatImage image;                // display-encoded; channels R, G, B (others ignored)
  std::vector<std::string> label;  // lines under the image
};

struct SheetRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// Where everything went, for callers and tests. Text boxes are the extents OIIO measures for
// the text as drawn (text_size), in sheet pixels.
struct ContactSheetLayout {
  int width = 0, height = 0;
  int columns = 0, rows = 0;
  std::vector<SheetRect> images;               // per cell
  std::vector<std::vector<SheetRect>> labels;  // per cell, per line
  std::vector<SheetRect> column_headings, row_headings;
};

// `frame` as a thumbnail of at most max_width x max_height: its R, G, B unchanged when it
// fits, else resized (aspect kept, OIIO's default filter, on the display-encoded values).
// Throws glint::Error when the image lacks R, G or B.
FloatImage make_thumbnail(const FloatImage& frame, int max_width, int max_height);

// The sheet of `cells` (thumbnails already, as made by make_thumbnail, or any size: cells are
// not scaled here). Errors: no cells, a missing or unreadable font (naming the file, with the
// package to install), text OIIO cannot draw, more headings than columns or rows, a sheet
// over kMaxContactSheetSize. `layout` gets the geometry when not null.
std::optional<FloatImage> make_contact_sheet(const std::vector<ContactSheetCell>& cells,
                                             const ContactSheetOptions& options, Diagnostics& diags,
                                             ContactSheetLayout* layout = nullptr);

}  // namespace glint::io
