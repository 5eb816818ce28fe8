#include "glint/batch/sweep.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "glint/core/diagnostic.h"
#include "glint/core/source_manager.h"
#include "glint/parse/parser.h"

using namespace glint;
using namespace glint::batch;

namespace {

// Parses one --param flag; the diagnostics' text is kept for exact comparison.
struct Parsed {
  SourceManager sources;
  Diagnostics diags;
  std::optional<SweepParam> param;
  std::string text() const { return format_diagnostics(diags, sources); }
};

std::unique_ptr<Parsed> parse(const std::string& arg) {
  auto p = std::make_unique<Parsed>();
  p->param = parse_param_flag(arg, p->sources, p->diags);
  return p;
}

std::vector<std::string> texts(const SweepParam& p) {
  std::vector<std::string> out;
  for (const SweepValue& v : p.values) out.push_back(v.text);
  return out;
}

SweepParam param_of(const std::string& arg) {
  auto p = parse(arg);
  EXPECT_TRUE(p->param) << p->text();
  return p->param ? *p->param : SweepParam{};
}

// ---- VALUES ------------------------------------------------------------------------------

TEST(SweepValues, LogRangeIsExactPowersOfTwo) {
  SweepParam p = param_of("shininess=1:128:log8");
  EXPECT_EQ(p.name, "shininess");
  ASSERT_EQ(p.values.size(), 8u);
  EXPECT_EQ(texts(p), (std::vector<std::string>{"1", "2", "4", "8", "16", "32", "64", "128"}));
  double expected = 1.0;
  for (const SweepValue& v : p.values) {
    EXPECT_EQ(v.kind, SweepValueKind::number);
    ASSERT_EQ(v.numbers.size(), 1u);
    EXPECT_EQ(v.numbers[0], expected);  // exactly, not within a tolerance
    expected *= 2.0;
  }
}

TEST(SweepValues, LinearRangeWithCountIncludesBothEnds) {
  SweepParam p = param_of("shininess=1:128:8");
  // 1 + 127 i / 7, rounded to 15 significant digits.
  EXPECT_EQ(texts(p), (std::vector<std::string>{"1", "19.1428571428571", "37.2857142857143",
                                                "55.4285714285714", "73.5714285714286",
                                                "91.7142857142857", "109.857142857143", "128"}));
  for (const SweepValue& v : p.values) {
    EXPECT_EQ(v.numbers[0], std::strtod(v.text.c_str(), nullptr)) << v.text;
  }
}

TEST(SweepValues, LinearRangeOfTenthsHasNoLastBitNoise) {
  SweepParam p = param_of("k=0:1:11");
  EXPECT_EQ(texts(p), (std::vector<std::string>{"0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6",
                                                "0.7", "0.8", "0.9", "1"}));
  EXPECT_EQ(p.values[3].numbers[0], 0.3);  // 0 + 3 * 0.1 would be 0.30000000000000004
  SweepParam down = param_of("k=1:-1:5");
  EXPECT_EQ(texts(down), (std::vector<std::string>{"1", "0.5", "0", "-0.5", "-1"}));
}

TEST(SweepValues, RangeEndpointsAreTheGivenNumbersExactly) {
  SweepParam p = param_of("k=0.1234567890123456789:1e2:3");
  EXPECT_EQ(p.values[0].numbers[0], 0.1234567890123456789);
  EXPECT_EQ(p.values[0].text, "0.12345678901234568");  // shortest text of that double
  EXPECT_EQ(p.values[2].text, "100");
  EXPECT_EQ(p.values[1].text, "50.0617283945062");
}

TEST(SweepValues, TextsReadBackThroughTheSceneLexerAsTheSameNumber) {
  // What goes into --set must be read by the scene's own value parser as exactly the value.
  SweepParam p = param_of("k=0.001:1000:log13");
  for (const SweepValue& v : p.values) {
    SourceManager sm;
    Diagnostics diags;
    uint32_t f = sm.add("<--set>", v.text);
    std::optional<ast::Value> read = parse::parse_value(f, 0, sm, diags);
    ASSERT_TRUE(read) << v.text << format_diagnostics(diags, sm);
    EXPECT_EQ(read->number, v.numbers[0]) << v.text;
  }
  EXPECT_EQ(p.values[1].text, "0.00316227766016838");  // half decades
  EXPECT_EQ(p.values[2].text, "0.01");
  EXPECT_EQ(p.values[10].text, "100");
}

TEST(SweepValues, AngleRangeKeepsItsUnit) {
  SweepParam p = param_of("cutoff=10deg:40deg:4");
  EXPECT_EQ(texts(p), (std::vector<std::string>{"10deg", "20deg", "30deg", "40deg"}));
  EXPECT_EQ(p.values[1].numbers[0], 20.0);
  EXPECT_EQ(p.values[1].unit, "deg");
}

TEST(SweepValues, ListItemsKeepTheirTextAsWritten) {
  SweepParam p = param_of("shininess= 1, .5 ,10,+50,2.5e-3");
  EXPECT_EQ(texts(p), (std::vector<std::string>{"1", ".5", "10", "+50", "2.5e-3"}));
  EXPECT_EQ(p.values[1].numbers[0], 0.5);
  EXPECT_EQ(p.values[3].numbers[0], 50.0);
}

TEST(SweepValues, VectorsNamesStringsAndRangesInOneList) {
  SweepParam colour = param_of("tint=[1 0 0],[0  1 0], [0 0 0.5]");
  EXPECT_EQ(texts(colour), (std::vector<std::string>{"[1 0 0]", "[0 1 0]", "[0 0 0.5]"}));
  EXPECT_EQ(colour.values[2].kind, SweepValueKind::vector);
  EXPECT_EQ(colour.values[2].numbers, (std::vector<double>{0, 0, 0.5}));
  EXPECT_EQ(file_text(colour.values[2]), "0_0_0.5");

  SweepParam model = param_of("model=phong,blinn_phong,\"a, b\"");
  EXPECT_EQ(texts(model), (std::vector<std::string>{"phong", "blinn_phong", "\"a, b\""}));
  EXPECT_EQ(model.values[1].kind, SweepValueKind::name);
  EXPECT_EQ(model.values[2].kind, SweepValueKind::string);
  EXPECT_EQ(model.values[2].label, "a, b");

  SweepParam mixed = param_of("k=1,2,10:30:3");
  EXPECT_EQ(texts(mixed), (std::vector<std::string>{"1", "2", "10", "20", "30"}));
}

TEST(SweepValues, LocationsPointIntoTheFlag) {
  auto p = parse("shininess=1,5");
  ASSERT_TRUE(p->param);
  EXPECT_EQ(p->sources.name(p->param->loc.file), "<--param>");
  EXPECT_EQ(p->param->loc.column, 1u);
  EXPECT_EQ(p->param->values[1].loc.column, 13u);
}

// Every malformed VALUES gives one diagnostic at the character it is about.
TEST(SweepValues, ErrorsAreLocatedWithAHint) {
  EXPECT_EQ(parse("shininess=1:128:x8")->text(),
            "<--param>:1:17: error: malformed count \"x8\"\n"
            "    1 | shininess=1:128:x8\n"
            "      |                 ^~\n"
            "hint: the count is a whole number, or log and a whole number: 8 or log8\n");
  EXPECT_EQ(parse("shininess=1,,5")->text(),
            "<--param>:1:13: error: expected a value before ','\n"
            "    1 | shininess=1,,5\n"
            "      |             ^\n"
            "hint: values look like 1,5,10,50 or 1:128:8 or 1:128:log8\n");
  EXPECT_EQ(parse("shininess=1,5,")->text(),
            "<--param>:1:14: error: expected a value after ','\n"
            "    1 | shininess=1,5,\n"
            "      |              ^\n"
            "hint: values look like 1,5,10,50 or 1:128:8 or 1:128:log8\n");
  EXPECT_EQ(parse("shininess=")->text(),
            "<--param>:1:11: error: expected values\n"
            "    1 | shininess=\n"
            "      |           ^\n"
            "hint: values look like 1,5,10,50 or 1:128:8 or 1:128:log8\n");
  EXPECT_EQ(parse("shininess=0:128:log8")->text(),
            "<--param>:1:11: error: the ends of a log range must be greater than 0\n"
            "    1 | shininess=0:128:log8\n"
            "      |           ^\n"
            "hint: use a linear range: 0:1:8\n");
  EXPECT_EQ(parse("k=1:2:log1")->text(),
            "<--param>:1:10: error: a range needs at least 2 values, not 1\n"
            "    1 | k=1:2:log1\n"
            "      |          ^\n"
            "hint: list a single value as it is: 32\n");
  EXPECT_EQ(parse("k=1.2.3,4")->text(),
            "<--param>:1:3: error: malformed number \"1.2.3\"\n"
            "    1 | k=1.2.3,4\n"
            "      |   ^~~~~\n"
            "hint: numbers look like 42, -1.5 or 2.5e-3\n");
  EXPECT_EQ(parse("k=1:2")->text(),
            "<--param>:1:3: error: malformed range \"1:2\"\n"
            "    1 | k=1:2\n"
            "      |   ^~~\n"
            "hint: a range is FIRST:LAST:COUNT or FIRST:LAST:logCOUNT, e.g. 1:128:8 or "
            "1:128:log8\n");
  EXPECT_EQ(parse("k=10deg:40:4")->text(),
            "<--param>:1:9: error: the ends of a range have different units: \"10deg\" and "
            "\"40\"\n"
            "    1 | k=10deg:40:4\n"
            "      |         ^~\n"
            "hint: write both ends with the same unit, e.g. 10deg:40deg:4\n");
  EXPECT_EQ(parse("c=[1 0,[0 1 0]")->text(),
            "<--param>:1:3: error: unterminated vector: missing ']'\n"
            "    1 | c=[1 0,[0 1 0]\n"
            "      |   ^\n"
            "hint: close the vector before the end\n");
  EXPECT_EQ(parse("k=1:1e999:3")->text(),
            "<--param>:1:5: error: number \"1e999\" is out of range\n"
            "    1 | k=1:1e999:3\n"
            "      |     ^~~~~\n"
            "hint: numbers must fit a double\n");
  EXPECT_EQ(parse("k=1:2:5000")->text(),
            "<--param>:1:7: error: 5000 values, more than the 4096 one parameter may take\n"
            "    1 | k=1:2:5000\n"
            "      |       ^~~~\n"
            "hint: sweep fewer values, or split the sweep\n");
  EXPECT_EQ(parse("shininess")->text(),
            "<--param>:1:1: error: expected NAME=VALUES\n"
            "    1 | shininess\n"
            "      | ^~~~~~~~~\n"
            "hint: e.g. --param shininess=1:128:log8\n");
  EXPECT_EQ(parse("2x=1")->text(),
            "<--param>:1:1: error: \"2x\" is not a parameter name\n"
            "    1 | 2x=1\n"
            "      | ^~\n"
            "hint: a parameter name is letters, digits and '_', e.g. --param "
            "shininess=1,8,64\n");
  auto p = parse("k=1,[1 [2]],x y");
  EXPECT_FALSE(p->param);
  EXPECT_EQ(p->diags.error_count(), 2u) << p->text();  // every bad item, not only the first
}

// ---- frames ------------------------------------------------------------------------------

TEST(SweepFrames, GridHasTheFirstParameterSlowest) {
  std::vector<SweepParam> params = {param_of("a=1,2"), param_of("b=x,y,z")};
  Diagnostics diags;
  std::vector<SweepFrame> frames = sweep_frames(params, SweepMode::grid, diags);
  ASSERT_FALSE(diags.has_errors());
  ASSERT_EQ(frames.size(), 6u);
  std::vector<std::vector<size_t>> choices;
  for (const SweepFrame& f : frames) {
    EXPECT_EQ(f.index, choices.size());
    choices.push_back(f.choice);
  }
  EXPECT_EQ(choices,
            (std::vector<std::vector<size_t>>{{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}}));
  std::vector<scene::ParamOverride> set = frame_overrides(params, frames[4]);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set[0].name, "a");
  EXPECT_EQ(set[0].value_text, "2");
  EXPECT_EQ(set[1].name, "b");
  EXPECT_EQ(set[1].value_text, "y");
}

TEST(SweepFrames, ZipPairsTheKthValues) {
  std::vector<SweepParam> params = {param_of("a=1:3:3"), param_of("b=x,y,z")};
  Diagnostics diags;
  std::vector<SweepFrame> frames = sweep_frames(params, SweepMode::zip, diags);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[2].choice, (std::vector<size_t>{2, 2}));
  EXPECT_EQ(frame_overrides(params, frames[1])[0].value_text, "2");
  EXPECT_EQ(frame_overrides(params, frames[1])[1].value_text, "y");
}

TEST(SweepFrames, ZipOfUnequalCountsIsAnError) {
  SourceManager sm;
  Diagnostics diags;
  std::vector<SweepParam> params = {*parse_param_flag("a=1:3:3", sm, diags),
                                    *parse_param_flag("b=x,y", sm, diags)};
  EXPECT_TRUE(sweep_frames(params, SweepMode::zip, diags).empty());
  EXPECT_EQ(format_diagnostics(diags, sm),
            "<--param>:1:1: error: a zip pairs equal numbers of values, but \"a\" has 3 and "
            "\"b\" has 2\n"
            "    1 | b=x,y\n"
            "      | ^\n"
            "hint: give every parameter the same count, or sweep a grid (without --zip)\n");
}

TEST(SweepFrames, AParameterSweptTwiceIsAnError) {
  SourceManager sm;
  Diagnostics diags;
  std::vector<SweepParam> params = {*parse_param_flag("a=1,2", sm, diags),
                                    *parse_param_flag("a=3", sm, diags)};
  EXPECT_TRUE(sweep_frames(params, SweepMode::grid, diags).empty());
  ASSERT_EQ(diags.items().size(), 2u);
  EXPECT_EQ(diags.items()[0].message, "parameter \"a\" is swept twice");
  EXPECT_EQ(diags.items()[0].loc.file, params[1].loc.file);
  EXPECT_EQ(diags.items()[1].message, "first swept here");
  EXPECT_EQ(diags.items()[1].loc.file, params[0].loc.file);
}

TEST(SweepFrames, TooLargeAGridAndNoParametersAreErrors) {
  std::vector<SweepParam> params = {param_of("a=1:41:41"), param_of("b=1:41:41"),
                                    param_of("c=1:41:41")};  // 68921 frames
  Diagnostics diags;
  EXPECT_TRUE(sweep_frames(params, SweepMode::grid, diags).empty());
  ASSERT_EQ(diags.items().size(), 1u);
  EXPECT_EQ(diags.items()[0].message, "the grid of \"a\", \"b\", \"c\" has more than 65536 frames");
  Diagnostics none;
  EXPECT_TRUE(sweep_frames({}, SweepMode::grid, none).empty());
  EXPECT_EQ(none.items().at(0).message, "a sweep needs at least one parameter");
}

// ---- output names ------------------------------------------------------------------------

struct Outputs {
  SourceManager sources;
  Diagnostics diags;
  std::vector<std::string> paths;
  std::string text() const { return format_diagnostics(diags, sources); }
};

std::unique_ptr<Outputs> outputs(const std::string& pattern, const std::vector<std::string>& flags,
                                 SweepMode mode = SweepMode::grid) {
  auto o = std::make_unique<Outputs>();
  std::vector<SweepParam> params;
  for (const std::string& f : flags) params.push_back(*parse_param_flag(f, o->sources, o->diags));
  std::vector<SweepFrame> frames = sweep_frames(params, mode, o->diags);
  uint32_t file = o->sources.add("<-o>", pattern);
  o->paths = sweep_output_paths(pattern, FileLoc{file, 1, 1, 1}, "scenes/ball.glint", params,
                                frames, o->diags);
  return o;
}

TEST(SweepOutputs, PlaceholdersExpand) {
  auto o = outputs("out/{scene}_{shininess}_{#}.png", {"shininess=1:128:log8"});
  EXPECT_EQ(o->paths,
            (std::vector<std::string>{"out/ball_1_0.png", "out/ball_2_1.png", "out/ball_4_2.png",
                                      "out/ball_8_3.png", "out/ball_16_4.png", "out/ball_32_5.png",
                                      "out/ball_64_6.png", "out/ball_128_7.png"}))
      << o->text();
  auto grid = outputs("{a}-{b}.exr", {"a=1,2", "b=[1 0 0],[0 1 0]"});
  EXPECT_EQ(grid->paths,
            (std::vector<std::string>{"1-1_0_0.exr", "1-0_1_0.exr", "2-1_0_0.exr", "2-0_1_0.exr"}));
}

TEST(SweepOutputs, IndexIsPaddedToTheLargestIndexOrToTheHashes) {
  auto o = outputs("f{#}.png", {"k=1:64:64"});
  ASSERT_EQ(o->paths.size(), 64u);
  EXPECT_EQ(o->paths[0], "f00.png");
  EXPECT_EQ(o->paths[63], "f63.png");
  auto ten = outputs("f{#}.png", {"k=1:10:10"});
  EXPECT_EQ(ten->paths[9], "f9.png");  // indices 0..9 need one digit
  auto blender = outputs("f_####.png", {"k=1,2,3"});
  EXPECT_EQ(blender->paths, (std::vector<std::string>{"f_0000.png", "f_0001.png", "f_0002.png"}));
  auto narrow = outputs("#.png", {"k=1:12:12"});
  EXPECT_EQ(narrow->paths[11], "11.png");  // at least one digit, more when needed
  auto braces = outputs("{{x}}_{#}.png", {"k=1,2"});
  EXPECT_EQ(braces->paths, (std::vector<std::string>{"{x}_0.png", "{x}_1.png"}));
}

TEST(SweepOutputs, UnknownPlaceholderIsAnErrorWithAHint) {
  EXPECT_EQ(outputs("{shinines}.png", {"shininess=1,2"})->text(),
            "<-o>:1:1: error: unknown placeholder {shinines} in the output pattern\n"
            "    1 | {shinines}.png\n"
            "      | ^~~~~~~~~~\n"
            "hint: did you mean {shininess}?\n");
  EXPECT_EQ(outputs("x_{zzzz}.png", {"k=1,2"})->text(),
            "<-o>:1:3: error: unknown placeholder {zzzz} in the output pattern\n"
            "    1 | x_{zzzz}.png\n"
            "      |   ^~~~~~\n"
            "hint: the placeholders are {#}, {scene}, {k}\n");
  EXPECT_EQ(outputs("x_{k.png", {"k=1,2"})->text(),
            "<-o>:1:3: error: unclosed '{' in the output pattern\n"
            "    1 | x_{k.png\n"
            "      |   ^\n"
            "hint: placeholders look like {shininess}; write {{ for a '{'\n");
  EXPECT_EQ(outputs("x}_{k}.png", {"k=1,2"})->text(),
            "<-o>:1:2: error: unmatched '}' in the output pattern\n"
            "    1 | x}_{k}.png\n"
            "      |  ^\n"
            "hint: write }} for a '}'\n");
}

TEST(SweepOutputs, TwoFramesWithOneNameAreAnErrorBeforeRendering) {
  EXPECT_EQ(outputs("{scene}.png", {"k=1,2"})->text(),
            "<-o>:1:1: error: frames 0 and 1 would both write \"ball.png\"\n"
            "    1 | {scene}.png\n"
            "      | ^~~~~~~~~~~\n"
            "hint: put {#} or a swept parameter such as {k} in the output pattern\n");
  // Only one parameter of a grid in the name; paths compared after normalisation.
  auto grid = outputs("out/./{a}.png", {"a=1,2", "b=3,4,5"});
  EXPECT_TRUE(grid->paths.empty());
  ASSERT_EQ(grid->diags.items().size(), 1u);
  EXPECT_EQ(grid->diags.items()[0].message,
            "frames 0 and 1 would both write \"out/./1.png\" (4 frames repeat an earlier "
            "frame's file)");
  // Equal values in a list collide too.
  EXPECT_EQ(outputs("{k}.png", {"k=1,5,1"})->diags.items().at(0).message,
            "frames 0 and 2 would both write \"1.png\"");
}

TEST(SweepOutputs, AValueWithASlashCannotNameAFile) {
  EXPECT_EQ(outputs("{name}.png", {"name=\"a/b\",c"})->text(),
            "<--param>:1:6: error: value \"a/b\" of \"name\" cannot go into a file name: it has "
            "'/'\n"
            "    1 | name=\"a/b\",c\n"
            "      |      ^~~~~\n"
            "hint: use {#} in the output pattern instead of this parameter\n");
}

TEST(SweepOutputs, DefaultPattern) {
  EXPECT_EQ(default_sweep_pattern("scenes/ball.glint", ""), "ball_{#}.png");
  EXPECT_EQ(default_sweep_pattern("scenes/ball.glint", "out/shiny.exr"),
            "scenes/out/shiny_{#}.exr");
  EXPECT_EQ(default_sweep_pattern("ball.glint", "/tmp/x.png"), "/tmp/x_{#}.png");
  EXPECT_EQ(default_sweep_pattern("a{b}.glint", ""), "a{{b}}_{#}.png");
}

// ---- manifest and sheet labels -----------------------------------------------------------

TEST(SweepManifest, CsvAndJsonHoldTheExactValues) {
  std::vector<SweepParam> params = {param_of("shininess=1:128:3"),
                                    param_of("tint=[1 0 0],[0 .5 0]"),
                                    param_of("model=phong,\"a, \\\"b\"")};
  params[0].values.resize(2);  // 1, 64.5: as many as the others, for a zip
  Diagnostics diags;
  std::vector<SweepFrame> frames = sweep_frames(params, SweepMode::zip, diags);
  ASSERT_FALSE(diags.has_errors());
  ASSERT_EQ(frames.size(), 2u);
  std::vector<std::string> files = {"out/a,0.png", "out/b 1.png"};
  EXPECT_EQ(manifest_csv(params, frames, files),
            "index,file,shininess,tint,model\n"
            "0,\"out/a,0.png\",1,[1 0 0],phong\n"
            "1,out/b 1.png,64.5,[0 .5 0],\"\"\"a, \\\"\"b\"\"\"\n");
  EXPECT_EQ(manifest_json("scenes/ball.glint", SweepMode::zip, params, frames, files),
            "{\n"
            "  \"scene\": \"scenes/ball.glint\",\n"
            "  \"mode\": \"zip\",\n"
            "  \"params\": [\"shininess\", \"tint\", \"model\"],\n"
            "  \"frames\": [\n"
            "    {\"index\": 0, \"file\": \"out/a,0.png\", \"values\": {\"shininess\": 1, "
            "\"tint\": [1, 0, 0], \"model\": \"phong\"}},\n"
            "    {\"index\": 1, \"file\": \"out/b 1.png\", \"values\": {\"shininess\": 64.5, "
            "\"tint\": [0, 0.5, 0], \"model\": \"a, \\\"b\"}}\n"
            "  ]\n"
            "}\n");
}

TEST(SweepManifest, AnglesAreJsonStrings) {
  std::vector<SweepParam> params = {param_of("cutoff=10deg,0.5rad")};
  Diagnostics diags;
  std::vector<SweepFrame> frames = sweep_frames(params, SweepMode::grid, diags);
  std::string json = manifest_json("s.glint", SweepMode::grid, params, frames, {"a", "b"});
  EXPECT_NE(json.find("\"values\": {\"cutoff\": \"10deg\"}"), std::string::npos) << json;
  EXPECT_NE(json.find("\"values\": {\"cutoff\": \"0.5rad\"}"), std::string::npos) << json;
  EXPECT_NE(json.find("\"mode\": \"grid\""), std::string::npos);
}

TEST(SweepSheetLabels, TwoParameterGridGetsHeadings) {
  std::vector<SweepParam> params = {param_of("a=1,2"), param_of("b=x,y,z")};
  Diagnostics diags;
  std::vector<SweepFrame> frames = sweep_frames(params, SweepMode::grid, diags);
  SweepSheetLabels labels = sweep_sheet_labels(params, SweepMode::grid, frames);
  EXPECT_EQ(labels.columns, 3);
  EXPECT_EQ(labels.column_headings, (std::vector<std::string>{"b=x", "b=y", "b=z"}));
  EXPECT_EQ(labels.row_headings, (std::vector<std::string>{"a=1", "a=2"}));
  ASSERT_EQ(labels.cells.size(), 6u);
  EXPECT_EQ(labels.cells[5], (std::vector<std::string>{"a=2", "b=z"}));

  SweepSheetLabels one = sweep_sheet_labels({params[1]}, SweepMode::grid,
                                            sweep_frames({params[1]}, SweepMode::grid, diags));
  EXPECT_EQ(one.columns, 0);
  EXPECT_TRUE(one.column_headings.empty());
  EXPECT_EQ(one.cells[1], (std::vector<std::string>{"b=y"}));
  SweepSheetLabels zip = sweep_sheet_labels(params, SweepMode::zip, {});
  EXPECT_TRUE(zip.row_headings.empty());
}

}  // namespace
