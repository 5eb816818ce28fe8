// The builders' one entry reader: values come substituted, read entries are marked used, an
// entry nothing reads is reported, and no_effect() is a located warning.
#include "scene/entry_reader.h"

#include <gtest/gtest.h>

#include "glint/parse/parser.h"
#include "scene/build_context.h"

namespace glint::scene {
namespace {

struct Fixture {
  explicit Fixture(std::string text) {
    file = sources.add("t.glint", std::move(text));
    doc = parse::parse_document(file, sources, diags);
  }
  SourceManager sources;
  Diagnostics diags;
  uint32_t file = 0;
  ast::Document doc;
};

TEST(EntryReader, SubstitutesMarksAndReportsTheUnread) {
  Fixture f("glint 1\nparam s = 32\ncamera { near 0.5  far $s }\n");
  ASSERT_FALSE(f.diags.has_errors());
  BuildContext cx(f.doc, {}, f.sources, f.diags);
  cx.params.define(f.doc.root.entries[0]);
  EntryReader r(f.doc.root.entries[1], cx);
  ASSERT_EQ(r.entries().size(), 2u);
  const ast::Entry* far = r.find("far");
  ASSERT_NE(far, nullptr);
  std::optional<ast::Value> v = r.value(*far);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, ast::ValueKind::number);
  EXPECT_EQ(v->number, 32.0);
  EXPECT_EQ(v->loc.line, 3u);
  EXPECT_EQ(v->loc.column, 24u);  // the use, not the definition
  r.finish();                     // `near` was never read
  ASSERT_EQ(f.diags.items().size(), 1u);
  EXPECT_EQ(f.diags.items()[0].message, "internal: key \"near\" in camera has no builder");
  EXPECT_EQ(f.diags.items()[0].loc.column, 10u);
}

TEST(EntryReader, NoEffectIsAWarningAtTheKey) {
  Fixture f("glint 1\ncamera { near 0.5 }\n");
  BuildContext cx(f.doc, {}, f.sources, f.diags);
  EntryReader r(f.doc.root.entries[0], cx);
  r.no_effect(r.entries()[0], "\"near\" has no effect", "remove it");
  r.finish();
  ASSERT_EQ(f.diags.items().size(), 1u);
  EXPECT_EQ(f.diags.items()[0].severity, Severity::warning);
  EXPECT_FALSE(f.diags.has_errors());
  EXPECT_EQ(format_diagnostics(f.diags, f.sources),
            "t.glint:2:10: warning: \"near\" has no effect\n"
            "    2 | camera { near 0.5 }\n"
            "      |          ^~~~\n"
            "hint: remove it\n");
}

}  // namespace
}  // namespace glint::scene
