#include "glint/io/contact_sheet.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/io/image_writer.h"

namespace fs = std::filesystem;
using namespace glint;
using namespace glint::io;

namespace {

// A w x h RGBA frame with a distinct, non-background value in every sample (alpha 1, which
// the sheet drops).
FloatImage frame(int w, int h, int seed) {
  FloatImage img;
  img.width = w;
  img.height = h;
  img.channel_names = {"R", "G", "B", "A"};
  img.pixels.resize(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float* p = img.pixel(x, y);
      p[0] = float((x * 7 + seed * 31) % 97) / 97.0f + 0.001f;
      p[1] = float((y * 5 + seed * 17) % 89) / 89.0f + 0.002f;
      p[2] = float((x + y + seed) % 83) / 83.0f + 0.003f;
      p[3] = 1.0f;
    }
  }
  return img;
}

bool inside(const SheetRect& r, int x, int y, int margin) {
  return x >= r.x - margin && x < r.x + r.width + margin && y >= r.y - margin &&
         y < r.y + r.height + margin;
}

bool is_background(const FloatImage& sheet, int x, int y, const ContactSheetOptions& o) {
  const float* p = sheet.pixel(x, y);
  return p[0] == o.background[0] && p[1] == o.background[1] && p[2] == o.background[2];
}

// Pixels of `box` that differ from the background.
int inked(const FloatImage& sheet, const SheetRect& box, const ContactSheetOptions& o) {
  int n = 0;
  for (int y = box.y; y < box.y + box.height; ++y) {
    for (int x = box.x; x < box.x + box.width; ++x) n += is_background(sheet, x, y, o) ? 0 : 1;
  }
  return n;
}

TEST(ContactSheet, GridOfTwoParametersWithHeadings) {
  const int w = 40, h = 30, pad = 4, line = 18;
  std::vector<ContactSheetCell> cells;
  for (int i = 0; i < 6; ++i) {
    cells.push_back({frame(w, h, i), {"a=" + std::to_string(i / 3), "b=" + std::to_string(i % 3)}});
  }
  ContactSheetOptions options;
  options.columns = 3;
  options.padding = pad;
  options.line_height = line;
  options.column_headings = {"b=0", "b=1", "b=2"};
  options.row_headings = {"a=0", "a=1"};
  Diagnostics diags;
  ContactSheetLayout layout;
  std::optional<FloatImage> sheet = make_contact_sheet(cells, options, diags, &layout);
  SourceManager sm;
  ASSERT_TRUE(sheet) << format_diagnostics(diags, sm);
  EXPECT_EQ(layout.columns, 3);
  EXPECT_EQ(layout.rows, 2);
  EXPECT_EQ(sheet->channel_names, (std::vector<std::string>{"R", "G", "B"}));

  // Size from the rule in the header: cells as wide as the widest of thumbnail and text.
  int text_w = 0;
  for (const auto& lines : layout.labels) {
    for (const SheetRect& r : lines) text_w = std::max(text_w, r.x + r.width);
  }
  int row_heading_w = 0;
  for (const SheetRect& r : layout.row_headings) {
    row_heading_w = std::max(row_heading_w, r.x + r.width - pad + pad);
  }
  const int cell_w = layout.images[1].x - layout.images[0].x - pad;
  EXPECT_GE(cell_w, w);
  const int cell_h = h + 2 * line;
  EXPECT_EQ(layout.images[3].y - layout.images[0].y, cell_h + pad);
  EXPECT_EQ(sheet->width, layout.images[0].x + 3 * (cell_w + pad));
  EXPECT_EQ(sheet->height, pad + (line + pad) + 2 * (cell_h + pad));
  EXPECT_EQ(layout.width, sheet->width);
  EXPECT_EQ(layout.height, sheet->height);
  EXPECT_EQ(layout.images[0].y, pad + line + pad);  // under the column headings
  EXPECT_GT(layout.images[0].x, pad);               // right of the row headings

  // Frames pasted bit for bit (alpha dropped).
  for (size_t i = 0; i < cells.size(); ++i) {
    const SheetRect& r = layout.images[i];
    ASSERT_EQ(r.width, w);
    ASSERT_EQ(r.height, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const float* src = cells[i].image.pixel(x, y);
        const float* dst = sheet->pixel(r.x + x, r.y + y);
        ASSERT_EQ(dst[0], src[0]);
        ASSERT_EQ(dst[1], src[1]);
        ASSERT_EQ(dst[2], src[2]);
      }
    }
  }

  // Text boxes have ink; everything outside images and text (plus a pixel of antialiasing)
  // is exactly the background.
  std::vector<SheetRect> boxes = layout.column_headings;
  boxes.insert(boxes.end(), layout.row_headings.begin(), layout.row_headings.end());
  for (const auto& lines : layout.labels) boxes.insert(boxes.end(), lines.begin(), lines.end());
  ASSERT_EQ(boxes.size(), 3u + 2u + 12u);
  for (const SheetRect& b : boxes) {
    EXPECT_GT(b.width, 10);
    EXPECT_GT(b.height, 5);
    EXPECT_GT(inked(*sheet, b, options), b.width * b.height / 10) << b.x << "," << b.y;
  }
  int stray = 0;
  for (int y = 0; y < sheet->height; ++y) {
    for (int x = 0; x < sheet->width; ++x) {
      bool covered = false;
      for (const SheetRect& r : layout.images) covered = covered || inside(r, x, y, 0);
      for (const SheetRect& b : boxes) covered = covered || inside(b, x, y, 1);
      if (!covered && !is_background(*sheet, x, y, options)) ++stray;
    }
  }
  EXPECT_EQ(stray, 0);
  // Label lines sit under their image, one line apart; headings above and left.
  EXPECT_GE(layout.labels[4][0].y, layout.images[4].y + h - 1);
  EXPECT_GE(layout.labels[4][1].y, layout.labels[4][0].y + line - 2);
  EXPECT_LT(layout.column_headings[2].y + layout.column_headings[2].height, layout.images[2].y);
  EXPECT_LT(layout.row_headings[1].x + layout.row_headings[1].width, layout.images[3].x);
  EXPECT_GE(layout.row_headings[1].y, layout.images[3].y);
}

TEST(ContactSheet, WrittenSheetQuantisesFramesLikeTheirOwnFiles) {
  fs::path dir = fs::temp_directory_path() / ("glint_sheet_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::vector<ContactSheetCell> cells = {
      {frame(16, 12, 1), {"k=1"}}, {frame(16, 12, 2), {"k=2"}}, {frame(16, 12, 3), {"k=3"}}};
  ContactSheetOptions options;
  Diagnostics diags;
  ContactSheetLayout layout;
  std::optional<FloatImage> sheet = make_contact_sheet(cells, options, diags, &layout);
  ASSERT_TRUE(sheet);
  EXPECT_EQ(layout.columns, 2);  // ceil(sqrt(3))
  EXPECT_EQ(layout.rows, 2);
  write_image((dir / "sheet.png").string(), *sheet, {PixelType::uint8, {}});
  write_image((dir / "f1.png").string(), cells[1].image, {PixelType::uint8, {}});
  FloatImage read_sheet = read_image((dir / "sheet.png").string());
  FloatImage read_frame = read_image((dir / "f1.png").string());
  ASSERT_EQ(read_sheet.width, layout.width);
  const SheetRect& r = layout.images[1];
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(read_sheet.pixel(r.x + x, r.y + y)[c], read_frame.pixel(x, y)[c]);
      }
    }
  }
  // Only the two images: no temporary file left.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2);
  fs::remove_all(dir);
}

TEST(ContactSheet, LargeFramesAreScaledDownSmallOnesKept) {
  FloatImage big = frame(640, 480, 0);
  FloatImage t = make_thumbnail(big, 320, 240);
  EXPECT_EQ(t.width, 320);
  EXPECT_EQ(t.height, 240);
  EXPECT_EQ(t.channel_names, (std::vector<std::string>{"R", "G", "B"}));
  FloatImage wide = make_thumbnail(frame(1000, 100, 0), 320, 240);
  EXPECT_EQ(wide.width, 320);
  EXPECT_EQ(wide.height, 32);
  FloatImage small = frame(20, 10, 5);
  FloatImage kept = make_thumbnail(small, 320, 240);
  ASSERT_EQ(kept.width, 20);
  ASSERT_EQ(kept.height, 10);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 20; ++x) {
      for (int c = 0; c < 3; ++c) ASSERT_EQ(kept.pixel(x, y)[c], small.pixel(x, y)[c]);
    }
  }
  // A constant frame stays that constant when scaled.
  FloatImage flat = frame(400, 400, 0);
  for (size_t i = 0; i < flat.pixels.size(); ++i) flat.pixels[i] = 0.25f;
  FloatImage flat_t = make_thumbnail(flat, 100, 100);
  EXPECT_EQ(flat_t.width, 100);
  EXPECT_NEAR(flat_t.pixel(50, 50)[1], 0.25f, 1e-6);
}

TEST(ContactSheet, MissingFontIsAnErrorNamingThePackage) {
  ContactSheetOptions options;
  options.font_path = "/nonexistent/NoSuchFont.ttf";
  Diagnostics diags;
  EXPECT_FALSE(make_contact_sheet({{frame(4, 4, 0), {"x"}}}, options, diags));
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].message,
            "contact sheet font \"/nonexistent/NoSuchFont.ttf\" not found");
  EXPECT_EQ(diags.items()[0].hint,
            "install the Debian package fonts-dejavu-core (scripts/install-deps.sh does)");
}

TEST(ContactSheet, BadRequestsAreErrors) {
  ContactSheetOptions options;
  Diagnostics none;
  EXPECT_FALSE(make_contact_sheet({}, options, none));
  EXPECT_EQ(none.items().at(0).message, "a contact sheet needs at least one frame");
  options.columns = 2;
  options.column_headings = {"a", "b", "c"};
  Diagnostics diags;
  EXPECT_FALSE(make_contact_sheet({{frame(4, 4, 0), {}}, {frame(4, 4, 1), {}}}, options, diags));
  EXPECT_EQ(diags.items().at(0).message,
            "a 2x1 contact sheet cannot take 3 column and 0 row headings");
}

}  // namespace
