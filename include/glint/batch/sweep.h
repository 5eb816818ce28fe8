// Parameter sweeps as values: the VALUES of `--param NAME=VALUES` (lists, linear and log
// ranges), the frames of a grid or a zip, each frame's --set overrides, output names from a
// pattern, the manifest text and the contact sheet's labels. Pure: it renders nothing, reads
// and writes no files and never prints; every mistake is a located diagnostic.
//
// VALUES (the same text in `--param` and in a scene's `sweep { param NAME "VALUES" }`):
//   items separated by ',' (not inside [ ] or " "), each one of
//     a number            1.5   45deg   -2e-3
//     a vector of numbers [1 0 0]
//     a name or a string  phong   "a b"
//     a linear range      A:B:N     N values from A to B inclusive, evenly spaced
//     a log range         A:B:logN  N values from A to B inclusive, evenly spaced in log(value)
//                                   (A and B > 0)
//   e.g. `1,5,10,50`, `1:128:8`, `1:128:log8`, `[1 0 0],[0 1 0]`, `10deg:40deg:4`.
// Exact text: an item written out keeps its text as written (trimmed), so `--set` sees what
// the user typed. A range's values are computed in double, rounded to 15 significant digits
// (DBL_DIG: every such decimal survives text -> double -> text) and written in the shortest
// form that reads back as that double; the double read back from the text *is* the value.
// So 1:128:log8 is exactly 1, 2, 4, 8, 16, 32, 64, 128 and 0:1:11 is exactly 0, 0.1, ... 1;
// both ends of a range are its endpoints exactly. Endpoints may carry the same angle unit
// (deg or rad), which every value then carries.
//
// Frames: several parameters make a cartesian grid in the order given, the first parameter
// slowest (frame = ((i0 * n1) + i1) * n2 + i2 ...), like nested loops written in that order;
// a zip pairs the k-th values of every parameter (equal counts required). Frame indices are
// 0-based.
//
// Output patterns: `{NAME}` a swept parameter's value as file text (see file_text()),
// `{scene}` the scene file's stem, `{#}` the frame index zero-padded to the width of the
// largest index, a run of `#` (Blender's `####`) the index padded to at least that many
// digits, `{{` and `}}` literal braces. Anything else in braces is an error; so is a pattern
// that gives two frames the same file (checked before anything renders).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/file_loc.h"
#include "glint/core/source_manager.h"
#include "glint/scene/build.h"
#include "glint/scene/scene.h"

namespace glint::batch {

// Values of one swept parameter: a range of a million values is a typo, not a study.
inline constexpr size_t kMaxSweepValues = 4096;
// Frames of one sweep, checked on the product before the grid is enumerated: three
// parameters of 100 values are a million renders, far beyond any contact sheet.
inline constexpr size_t kMaxSweepFrames = 65536;
// Significant digits of a range's generated values: DBL_DIG, the most that every decimal
// keeps through text -> double -> text, and enough to drop the last-bit noise of pow/exp.
inline constexpr int kSweepValueDigits = 15;

enum class SweepValueKind { number, vector, name, string };

struct SweepValue {
  SweepValueKind kind = SweepValueKind::number;
  // Scene-value text: the VALUE of `--set NAME=VALUE` and of the manifest (`19.1428571428571`,
  // `45deg`, `[1 0 0]`, `phong`, `"a b"` with its quotes).
  std::string text;
  // number: one element; vector: every element. Units are not applied (45deg is 45).
  std::vector<double> numbers;
  // Each element's text, for a vector (`[1 0.5 0]` -> "1", "0.5", "0").
  std::vector<std::string> element_texts;
  std::string unit;      // number: "deg", "rad" or empty
  std::string label;     // name or string contents (without quotes)
  FileLoc loc = kNoLoc;  // the item in the VALUES text; a range's values share its location
};

struct SweepParam {
  std::string name;
  FileLoc loc = kNoLoc;  // the NAME
  std::vector<SweepValue> values;
};

enum class SweepMode { grid, zip };

struct SweepFrame {
  size_t index = 0;
  std::vector<size_t> choice;  // per parameter, in parameter order: the index of its value
};

// Where bytes [offset, offset + length) of a VALUES or pattern text are spelled: in a scene's
// sweep block, SweepText::at (escapes counted as written); on the command line, locate_from.
using TextLocator = std::function<FileLoc(size_t offset, size_t length)>;
// Text spelled on one line from `first`: byte k is at column first.column + k.
TextLocator locate_from(FileLoc first);

// Parses VALUES, each diagnostic at at(offset, length) of the text it is about.
std::optional<std::vector<SweepValue>> parse_sweep_values(std::string_view text,
                                                          const TextLocator& at,
                                                          Diagnostics& diags);
// Parses VALUES. `first` is the location of its first character; a diagnostic's column is
// first.column plus the offset of the character it is about (VALUES is one line). nullopt
// after an error.
std::optional<std::vector<SweepValue>> parse_sweep_values(std::string_view text, FileLoc first,
                                                          Diagnostics& diags);

// `NAME=VALUES` of one --param flag. The text is added to `sources` as "<--param>", so a
// diagnostic prints like `<--param>:1:17: error: ...` with the flag echoed and a caret.
std::optional<SweepParam> parse_param_flag(const std::string& arg, SourceManager& sources,
                                           Diagnostics& diags);

// Every frame, in order (see the header comment). Errors: no parameters, a parameter swept
// twice, unequal counts in a zip, more than kMaxSweepFrames frames. Empty after an error.
std::vector<SweepFrame> sweep_frames(const std::vector<SweepParam>& params, SweepMode mode,
                                     Diagnostics& diags);

// The parameters of a scene's sweep block (Scene::sweep, read by scene/sweep_block.h), each
// VALUES read where the scene spells it. nullopt after an error; every parameter is read.
std::optional<std::vector<SweepParam>> sweep_block_params(const SweepBlock& block,
                                                          Diagnostics& diags);

// What `glint check` reports about a scene's sweep block beyond its shape: every VALUES, the
// frames (a zip's counts, kMaxSweepFrames), `overrides` (--set) of a swept parameter, and the
// output pattern (its `file`, else the default one: placeholders, two frames with one file).
// False after an error. Everything a `glint render` of the scene checks before it renders.
bool check_sweep_block(const Scene& scene, const std::vector<scene::ParamOverride>& overrides,
                       Diagnostics& diags);

// The overrides that render `frame`: one `--set NAME=text` per parameter.
std::vector<scene::ParamOverride> frame_overrides(const std::vector<SweepParam>& params,
                                                  const SweepFrame& frame);

// A value as it appears in a file name: numbers and names as written, a vector's elements
// joined by '_' (`[1 0 0]` -> `1_0_0`), a string's contents.
std::string file_text(const SweepValue& value);

// The default output pattern: the scene's output file with `_{#}` before its extension
// (relative to the scene file's folder, as `glint render` reads it), else `{scene}_{#}.png`
// in the current folder, as `glint render` writes SCENE.png there.
std::string default_sweep_pattern(const std::string& scene_path, const std::string& output_file);

// The file of every frame from `pattern` (at `first`, as in parse_sweep_values). Errors:
// unknown or unclosed placeholders, a value whose file text has '/' or is empty, and two
// frames with the same (lexically normalised) path, named by their indices. Empty after an
// error.
std::vector<std::string> sweep_output_paths(std::string_view pattern, FileLoc first,
                                            const std::string& scene_path,
                                            const std::vector<SweepParam>& params,
                                            const std::vector<SweepFrame>& frames,
                                            Diagnostics& diags);

// The same, each diagnostic at at(offset, length) of the pattern.
std::vector<std::string> sweep_output_paths(std::string_view pattern, const TextLocator& at,
                                            const std::string& scene_path,
                                            const std::vector<SweepParam>& params,
                                            const std::vector<SweepFrame>& frames,
                                            Diagnostics& diags);

// The manifest: one line per frame with its index, file and every parameter's exact text.
// CSV: a header `index,file,NAME...`, RFC 4180 quoting where a field needs it.
std::string manifest_csv(const std::vector<SweepParam>& params,
                         const std::vector<SweepFrame>& frames,
                         const std::vector<std::string>& files);
// JSON: {"scene", "mode", "params": [names], "frames": [{"index", "file", "values": {NAME:
// value}}]}; numbers as JSON numbers (the same double as the text), vectors as arrays, angles
// as their text ("45deg"), names and strings as JSON strings.
std::string manifest_json(const std::string& scene_path, SweepMode mode,
                          const std::vector<SweepParam>& params,
                          const std::vector<SweepFrame>& frames,
                          const std::vector<std::string>& files);

// What the contact sheet prints: each frame's label lines (`NAME=text`, one per parameter)
// and, for a grid of exactly two parameters, the column count and headings (columns are the
// second parameter's values, rows the first's). Otherwise columns = 0 (the sheet's choice)
// and no headings.
struct SweepSheetLabels {
  int columns = 0;
  std::vector<std::vector<std::string>> cells;  // per frame
  std::vector<std::string> column_headings, row_headings;
};
SweepSheetLabels sweep_sheet_labels(const std::vector<SweepParam>& params, SweepMode mode,
                                    const std::vector<SweepFrame>& frames);

}  // namespace glint::batch
