// OIIO's ImageBufAlgo (through the image module, io/oiio_module.h) draws the text and resizes
// large frames; its failures become diagnostics here. Pasting is a plain copy of floats, so a
// frame that fits its cell arrives in the sheet bit for bit.
#include "glint/io/contact_sheet.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "glint/core/error.h"
#include "io/oiio_module.h"

namespace glint::io {

namespace {

namespace fs = std::filesystem;

// The offsets of R, G and B in `image`'s channels. Throws glint::Error when one is missing.
std::array<int, 3> rgb_offsets(const FloatImage& image) {
  std::array<int, 3> at{};
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    auto it = std::find(image.channel_names.begin(), image.channel_names.end(), names[c]);
    if (it == image.channel_names.end()) {
      throw Error(fmt::format("contact sheet: an image has no {} channel", names[c]));
    }
    at[c] = int(it - image.channel_names.begin());
  }
  return at;
}

FloatImage rgb_copy(const FloatImage& frame) {
  std::array<int, 3> at = rgb_offsets(frame);
  FloatImage out;
  out.width = frame.width;
  out.height = frame.height;
  out.channel_names = {"R", "G", "B"};
  out.pixels.resize(size_t(frame.width) * size_t(frame.height) * 3);
  const size_t n = size_t(frame.width) * size_t(frame.height);
  const size_t stride = size_t(frame.channels());
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c)
      out.pixels[i * 3 + size_t(c)] = frame.pixels[i * stride + size_t(at[c])];
  }
  return out;
}

struct TextBox {
  int xbegin = 0, xend = 0, ybegin = 0, yend = 0;  // relative to the baseline origin
};

}  // namespace

FloatImage make_thumbnail(const FloatImage& frame, int max_width, int max_height) {
  FloatImage rgb = rgb_copy(frame);
  if (rgb.width <= max_width && rgb.height <= max_height) return rgb;
  double scale = std::min(double(max_width) / rgb.width, double(max_height) / rgb.height);
  int w = std::max(1, int(std::lround(rgb.width * scale)));
  int h = std::max(1, int(std::lround(rgb.height * scale)));
  std::string why;
  const OiioModule* oiio = oiio_module(why);
  FloatImage out;
  if (!oiio || !oiio->resize(rgb, w, h, out, why))
    throw Error("contact sheet: resizing failed: " + why);
  return out;
}

std::optional<FloatImage> make_contact_sheet(const std::vector<ContactSheetCell>& cells,
                                             const ContactSheetOptions& options, Diagnostics& diags,
                                             ContactSheetLayout* layout_out) {
  if (cells.empty()) {
    diags.error(kNoLoc, "a contact sheet needs at least one frame");
    return std::nullopt;
  }
  const std::string& font = options.font_path;
  if (!fs::is_regular_file(font) || !std::ifstream(font).good()) {
    diags.error(kNoLoc, fmt::format("contact sheet font \"{}\" not found", font),
                "install the Debian package fonts-dejavu-core (scripts/install-deps.sh does)");
    return std::nullopt;
  }
  const int pad = options.padding;
  const int line_height = std::max(options.line_height, options.font_size);

  // Measures every text once; an unreadable font or text OIIO cannot draw is an error here.
  bool measured = true;
  auto measure = [&](const std::string& text) {
    if (text.empty()) return TextBox{};
    std::string why;
    const OiioModule* oiio = oiio_module(why);
    TextExtent r;
    if (!oiio || !oiio->text_size(text, options.font_size, font, r, why)) {
      if (measured) {
        diags.error(kNoLoc,
                    fmt::format("cannot draw \"{}\" with the font \"{}\"{}", text, font,
                                why.empty() ? std::string() : ": " + why),
                    "is it a TrueType or OpenType font file?");
      }
      measured = false;
      return TextBox{};
    }
    return TextBox{r.xbegin, r.xend, r.ybegin, r.yend};
  };

  const int n = int(cells.size());
  const int columns =
      options.columns > 0 ? std::min(options.columns, n) : int(std::ceil(std::sqrt(double(n))));
  const int rows = (n + columns - 1) / columns;
  if (int(options.column_headings.size()) > columns || int(options.row_headings.size()) > rows) {
    diags.error(kNoLoc, fmt::format("a {}x{} contact sheet cannot take {} column and {} row "
                                    "headings",
                                    columns, rows, options.column_headings.size(),
                                    options.row_headings.size()));
    return std::nullopt;
  }

  int thumb_w = 0, thumb_h = 0, text_w = 0;
  size_t lines = 0;
  std::vector<std::vector<TextBox>> label_boxes(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    thumb_w = std::max(thumb_w, cells[i].image.width);
    thumb_h = std::max(thumb_h, cells[i].image.height);
    lines = std::max(lines, cells[i].label.size());
    for (const std::string& line : cells[i].label) {
      label_boxes[i].push_back(measure(line));
      text_w = std::max(text_w, label_boxes[i].back().xend);
    }
  }
  std::vector<TextBox> column_boxes, row_boxes;
  for (const std::string& h : options.column_headings) {
    column_boxes.push_back(measure(h));
    text_w = std::max(text_w, column_boxes.back().xend);
  }
  int row_heading_w = 0;
  for (const std::string& h : options.row_headings) {
    row_boxes.push_back(measure(h));
    row_heading_w = std::max(row_heading_w, row_boxes.back().xend + pad);
  }
  if (!measured) return std::nullopt;

  const int cell_w = std::max(thumb_w, text_w);
  const int cell_h = thumb_h + int(lines) * line_height;
  const int header_h = options.column_headings.empty() ? 0 : line_height + pad;
  const int64_t width = pad + row_heading_w + int64_t(columns) * (cell_w + pad);
  const int64_t height = pad + header_h + int64_t(rows) * (cell_h + pad);
  if (width > kMaxContactSheetSize || height > kMaxContactSheetSize) {
    diags.error(kNoLoc,
                fmt::format("the contact sheet would be {}x{} pixels, more than {} on a side",
                            width, height, kMaxContactSheetSize),
                "use smaller thumbnails");
    return std::nullopt;
  }

  ContactSheetLayout layout;
  layout.width = int(width);
  layout.height = int(height);
  layout.columns = columns;
  layout.rows = rows;
  FloatImage sheet;
  sheet.width = layout.width;
  sheet.height = layout.height;
  sheet.channel_names = {"R", "G", "B"};
  sheet.pixels.resize(size_t(sheet.width) * size_t(sheet.height) * 3);
  for (size_t i = 0; i < sheet.pixels.size(); i += 3) {
    for (size_t c = 0; c < 3; ++c) sheet.pixels[i + c] = options.background[c];
  }

  // Texts to draw: where the baseline starts, and the measured box.
  struct Text {
    const std::string* text;
    int x, baseline;
    TextBox box;
  };
  std::vector<Text> texts;
  auto place = [&](const std::string& text, int x, int baseline, const TextBox& box) {
    texts.push_back({&text, x, baseline, box});
    return SheetRect{x + box.xbegin, baseline + box.ybegin, box.xend - box.xbegin,
                     box.yend - box.ybegin};
  };

  auto cell_x = [&](int column) { return pad + row_heading_w + column * (cell_w + pad); };
  auto cell_y = [&](int row) { return pad + header_h + row * (cell_h + pad); };
  for (int i = 0; i < n; ++i) {
    const FloatImage& img = cells[size_t(i)].image;
    const int x0 = cell_x(i % columns), y0 = cell_y(i / columns);
    std::array<int, 3> at;
    try {
      at = rgb_offsets(img);
    } catch (const Error& e) {
      diags.error(kNoLoc, fmt::format("{} (frame {})", e.what(), i));
      return std::nullopt;
    }
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        const float* src = img.pixel(x, y);
        float* dst = sheet.pixel(x0 + x, y0 + y);
        for (int c = 0; c < 3; ++c) dst[c] = src[at[size_t(c)]];
      }
    }
    layout.images.push_back({x0, y0, img.width, img.height});
    layout.labels.emplace_back();
    for (size_t k = 0; k < cells[size_t(i)].label.size(); ++k) {
      int baseline = y0 + thumb_h + int(k) * line_height + options.font_size;
      layout.labels.back().push_back(
          place(cells[size_t(i)].label[k], x0, baseline, label_boxes[size_t(i)][k]));
    }
  }
  for (size_t j = 0; j < column_boxes.size(); ++j) {
    layout.column_headings.push_back(place(options.column_headings[j], cell_x(int(j)),
                                           pad + options.font_size, column_boxes[j]));
  }
  for (size_t j = 0; j < row_boxes.size(); ++j) {
    int baseline = cell_y(int(j)) + (thumb_h + options.font_size) / 2;
    layout.row_headings.push_back(place(options.row_headings[j], pad, baseline, row_boxes[j]));
  }

  std::string why;
  const OiioModule* oiio = oiio_module(why);
  if (!oiio) {
    diags.error(kNoLoc, "cannot make the contact sheet: " + why);
    return std::nullopt;
  }
  const std::vector<float> colour(options.text_color.begin(), options.text_color.end());
  for (const Text& t : texts) {
    if (t.text->empty()) continue;
    if (!oiio->render_text(sheet, t.x, t.baseline, *t.text, options.font_size, font, colour, why)) {
      diags.error(kNoLoc, fmt::format("cannot draw \"{}\" on the contact sheet: {}", *t.text, why));
      return std::nullopt;
    }
  }
  if (layout_out) *layout_out = std::move(layout);
  return sheet;
}

}  // namespace glint::io
