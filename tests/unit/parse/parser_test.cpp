#include "glint/parse/parser.h"

#include <gtest/gtest.h>

#include "glint/parse/schema.h"

namespace glint::parse {
namespace {

struct Parsed {
  SourceManager sm;
  Diagnostics diags;
  ast::Document doc;
  std::vector<std::string> messages() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags.items()) {
      if (d.severity == Severity::error) out.push_back(d.message);
    }
    return out;
  }
  std::string errors() const { return format_diagnostics(diags, sm); }
};

std::unique_ptr<Parsed> parse_text(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  uint32_t f = p->sm.add("t.glint", text);
  p->doc = parse_document(f, p->sm, p->diags);
  return p;
}

TEST(Parser, SplitsSeveralEntriesPerLineByArity) {
  auto p = parse_text("glint 1\nimage { size 800 600  samples 4  background [0.05 0.05 0.08] }\n");
  ASSERT_FALSE(p->diags.has_errors()) << p->errors();
  EXPECT_EQ(p->doc.version, 1);
  ASSERT_EQ(p->doc.root.entries.size(), 1u);
  const ast::Entry& image = p->doc.root.entries[0];
  EXPECT_EQ(image.key, "image");
  ASSERT_TRUE(image.block);
  ASSERT_EQ(image.block->entries.size(), 3u);
  const auto& size = image.block->entries[0];
  EXPECT_EQ(size.key, "size");
  ASSERT_EQ(size.values.size(), 2u);
  EXPECT_DOUBLE_EQ(size.values[0].number, 800);
  EXPECT_DOUBLE_EQ(size.values[1].number, 600);
  EXPECT_EQ(image.block->entries[1].key, "samples");
  const auto& bg = image.block->entries[2];
  ASSERT_EQ(bg.values.size(), 1u);
  EXPECT_EQ(bg.values[0].kind, ast::ValueKind::vector);
  ASSERT_EQ(bg.values[0].elements.size(), 3u);
  EXPECT_DOUBLE_EQ(bg.values[0].elements[2].number, 0.08);
  EXPECT_EQ(bg.values[0].loc.column, 45u);
  EXPECT_EQ(bg.values[0].loc.length, 16u);  // the whole [ ... ]
}

TEST(Parser, NestedBlocksAndNamedEntries) {
  auto p = parse_text(
      "glint 1\n"
      "light key spot { position [2 4 3] cutoff 30deg }\n"
      "material m { diffuse 0.5 back { diffuse [1 0 0] } }\n"
      "object o { icosphere 3 material { diffuse 1 } rotate 90deg [0 1 0] }\n"
      "param s = \"text\"\n");
  ASSERT_FALSE(p->diags.has_errors()) << p->errors();
  const auto& entries = p->doc.root.entries;
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].values[0].text, "key");
  EXPECT_EQ(entries[0].values[1].text, "spot");
  EXPECT_EQ(entries[0].block->entries[1].values[0].unit, ast::Unit::deg);
  const auto& back = entries[1].block->entries[1];
  EXPECT_EQ(back.key, "back");
  ASSERT_TRUE(back.block);
  EXPECT_EQ(back.block->entries[0].key, "diffuse");
  const auto& obj = entries[2].block->entries;
  ASSERT_EQ(obj.size(), 3u);
  EXPECT_EQ(obj[1].key, "material");
  EXPECT_TRUE(obj[1].values.empty());
  ASSERT_TRUE(obj[1].block);
  EXPECT_EQ(obj[2].values.size(), 2u);
  EXPECT_EQ(entries[3].key, "param");
  EXPECT_EQ(entries[3].values[0].text, "s");
  EXPECT_EQ(entries[3].values[1].kind, ast::ValueKind::string);
}

TEST(Parser, MaterialNameOrInlineBlock) {
  auto p = parse_text("glint 1\nobject o { material plastic shading phong cube 1 }\n");
  ASSERT_FALSE(p->diags.has_errors()) << p->errors();
  const auto& obj = p->doc.root.entries[0].block->entries;
  ASSERT_EQ(obj.size(), 3u);
  EXPECT_EQ(obj[0].values[0].text, "plastic");
  EXPECT_FALSE(obj[0].block);
}

TEST(Parser, KeysEndValueListsSoArityMistakesAreCaught) {
  auto p = parse_text("glint 1\nimage { size 800 samples 4 }\nambient 0.2 0.2 0.2\n");
  EXPECT_EQ(p->messages(), (std::vector<std::string>{
                               "\"size\" expects 2 values, found 1",
                               "too many values for \"ambient\" (it takes 1)",
                           }));
  EXPECT_TRUE(p->doc.root.entries[0].block->entries[0].malformed);
  EXPECT_EQ(p->doc.root.entries[0].block->entries[1].key, "samples");
}

TEST(Parser, RecoversAndReportsEveryError) {
  auto p = parse_text(
      "glint 1\n"
      "imag { size 1 1 }\n"
      "camera { fov 45deg  positon [0 0 1]  far 10 }\n"
      "} \n"
      "light a point { diffuse [1 1 1] diffuse [0 0 0] position [0 0 0] }\n"
      "object o { cube 1 shading }\n");
  EXPECT_EQ(p->messages(), (std::vector<std::string>{
                               "unknown key \"imag\" at top level",
                               "unknown key \"positon\" in camera block",
                               "unmatched '}'",
                               "duplicate key \"diffuse\" in light block",
                               "\"shading\" expects a value, found '}'",
                           }));
  // Recovery kept the good entries around the bad ones.
  ASSERT_EQ(p->doc.root.entries.size(), 3u);
  EXPECT_EQ(p->doc.root.entries[0].block->entries.size(), 2u);  // fov, far
  EXPECT_EQ(p->doc.root.entries[1].block->entries.size(), 2u);  // diffuse, position
}

TEST(Parser, MisspelledKeyAfterCompleteEntry) {
  auto p = parse_text("glint 1\nmaterial m { diffuse 1 shinyness 32 }\n");
  EXPECT_EQ(p->messages(),
            (std::vector<std::string>{"unknown key \"shinyness\" in material block"}));
  EXPECT_EQ(p->diags.items()[0].hint, "did you mean \"shininess\"?");
}

TEST(Parser, UnknownKeyHints) {
  auto p = parse_text("glint 1\ncamera { fvo 45deg }\n");
  ASSERT_EQ(p->diags.items().size(), 1u);
  EXPECT_EQ(p->diags.items()[0].hint, "did you mean \"fov\"?");
}

TEST(Parser, UnclosedBlockBeforeTopLevelKey) {
  auto p = parse_text("glint 1\ncamera { fov 45deg\nlight a point { position [0 0 0] }\n");
  EXPECT_EQ(p->messages(), (std::vector<std::string>{"unterminated camera block: missing '}'"}));
  ASSERT_EQ(p->doc.root.entries.size(), 2u);
  EXPECT_EQ(p->doc.root.entries[1].key, "light");
}

TEST(Parser, VersionLine) {
  EXPECT_EQ(parse_text("image { }")->messages(),
            (std::vector<std::string>{"missing version line"}));
  EXPECT_EQ(parse_text("glint 2\n")->messages(),
            (std::vector<std::string>{"unsupported format version 2"}));
  EXPECT_EQ(parse_text("glint 1.0\n")->messages(),
            (std::vector<std::string>{"version \"1.0\" is not an integer"}));
  EXPECT_EQ(parse_text("")->messages(), (std::vector<std::string>{"missing version line"}));
  EXPECT_EQ(parse_text("// comment first\n\nglint 1\n")->messages(), std::vector<std::string>{});
}

TEST(Parser, NestingCapOnVectors) {
  std::string text = "glint 1\nambient " + std::string(100000, '[');
  auto p = parse_text(text);
  auto m = p->messages();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "vectors nested more than 32 deep");
  EXPECT_EQ(m[1], "unterminated vector: missing ']'");
}

TEST(Parser, DeepBracesDoNotRecurse) {
  std::string text = "glint 1\nimage " + std::string(100000, '{') + std::string(100000, '}');
  auto p = parse_text(text);
  EXPECT_EQ(p->messages(), (std::vector<std::string>{"expected a key in image block, found '{'"}));
  std::string open_only = "glint 1\nimage " + std::string(100000, '{');
  auto q = parse_text(open_only);
  EXPECT_EQ(q->messages(), (std::vector<std::string>{"expected a key in image block, found '{'",
                                                     "unterminated image block: missing '}'"}));
}

TEST(Parser, MeshVectorsOfVectors) {
  auto p = parse_text(
      "glint 1\nobject t { mesh { positions [[0 0 0] [1 0 0] [0 1 0]] indices [0 1 2] } }\n");
  ASSERT_FALSE(p->diags.has_errors()) << p->errors();
  const auto& mesh = p->doc.root.entries[0].block->entries[0];
  const auto& pos = mesh.block->entries[0].values[0];
  ASSERT_EQ(pos.elements.size(), 3u);
  EXPECT_EQ(pos.elements[1].elements[0].number, 1.0);
}

TEST(Parser, ValueForOverrides) {
  SourceManager sm;
  Diagnostics diags;
  uint32_t f = sm.add("<--set>", "color=[1 0.5 $x]");
  auto v = parse_value(f, 6, sm, diags);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, ast::ValueKind::vector);
  ASSERT_EQ(v->elements.size(), 3u);
  EXPECT_EQ(v->elements[2].kind, ast::ValueKind::param_ref);
  EXPECT_EQ(v->loc.column, 7u);

  uint32_t g = sm.add("<--set>", "n=1 2");
  EXPECT_FALSE(parse_value(g, 2, sm, diags));
  ASSERT_EQ(diags.error_count(), 1u);
  EXPECT_EQ(diags.items()[0].message, "unexpected number 2 after the value");
}

TEST(Schema, EveryBlockKeyHasUsage) {
  const BlockSchema& root = root_schema();
  std::vector<const BlockSchema*> todo{&root};
  size_t blocks = 0;
  while (!todo.empty()) {
    const BlockSchema* s = todo.back();
    todo.pop_back();
    ++blocks;
    for (const KeySpec& k : s->keys) {
      EXPECT_FALSE(k.usage.empty()) << k.key;
      EXPECT_EQ(k.block != BlockRule::none, k.child != nullptr) << k.key;
      if (k.child && k.child != s) todo.push_back(k.child);
    }
  }
  EXPECT_GE(blocks, 10u);
  EXPECT_NE(root.find("object"), nullptr);
  EXPECT_EQ(root.find("objet"), nullptr);
}

}  // namespace
}  // namespace glint::parse
