// The builder's {word, enum} tables and the schema's usage strings name the same words in the
// same order, and every enum value has exactly one word.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "glint/parse/schema.h"
#include "glint/scene/enum_words.h"

namespace glint::scene {
namespace {

const parse::KeySpec& key_in(std::string_view block, std::string_view key) {
  const parse::BlockSchema* schema = &parse::root_schema();
  if (!block.empty()) schema = schema->find(block)->child;
  const parse::KeySpec* spec = schema->find(key);
  EXPECT_NE(spec, nullptr) << block << " " << key;
  return *spec;
}

template <typename E, size_t N>
std::string words_of(const EnumTable<E, N>& t) {
  std::string out;
  for (const EnumWord<E>& w : t.words) out += (out.empty() ? "" : "|") + std::string(w.word);
  return out;
}

template <typename E, size_t N>
void expect_one_word_per_value(const EnumTable<E, N>& t) {
  std::set<int> values;
  std::set<std::string_view> words;
  for (const EnumWord<E>& w : t.words) {
    values.insert(int(w.value));
    words.insert(w.word);
  }
  EXPECT_EQ(values.size(), N) << t.key;
  EXPECT_EQ(words.size(), N) << t.key;
  for (int i = 0; i < int(N); ++i) EXPECT_TRUE(values.count(i)) << t.key << " lacks value " << i;
}

TEST(EnumWords, SchemaUsageListsTheTableWords) {
  EXPECT_EQ(key_in("object", "shading").usage, "shading " + words_of(kShadingWords));
  EXPECT_EQ(key_in("object", "cull").usage, "cull " + words_of(kCullWords));
  EXPECT_EQ(key_in("object", "normals").usage, "normals " + words_of(kNormalsWords));
  EXPECT_EQ(key_in("object", "sphere_normals").usage,
            "sphere_normals " + words_of(kSphereNormalsWords));
  EXPECT_EQ(key_in("camera", "projection").usage, "projection " + words_of(kProjectionWords));
  EXPECT_EQ(key_in("gltf", "shading").usage, "shading " + words_of(kShadingWords));
  EXPECT_EQ(key_in("gltf", "cull").usage, "cull " + words_of(kCullWords));
  const parse::KeySpec& over = key_in("gltf", "override");
  EXPECT_EQ(over.child->find("shading")->usage, "shading " + words_of(kShadingWords));
  EXPECT_EQ(over.child->find("cull")->usage, "cull " + words_of(kCullWords));
  EXPECT_EQ(key_in("", "light").usage, "light NAME " + words_of(kLightTypeWords) + " { ... }");
  const parse::KeySpec& mesh = key_in("object", "mesh");
  const parse::KeySpec* weighting = mesh.child->find("weighting");
  ASSERT_NE(weighting, nullptr);
  EXPECT_EQ(weighting->usage, "weighting " + words_of(kWeightingWords));
}

TEST(EnumWords, EveryValueHasOneWord) {
  expect_one_word_per_value(kShadingWords);
  expect_one_word_per_value(kCullWords);
  expect_one_word_per_value(kNormalsWords);
  expect_one_word_per_value(kSphereNormalsWords);
  expect_one_word_per_value(kProjectionWords);
  expect_one_word_per_value(kLightTypeWords);
  expect_one_word_per_value(kWeightingWords);
}

TEST(EnumWords, WordOfMapsByValueNotPosition) {
  EXPECT_EQ(word_of(kShadingWords, ShadingModel::blinn_phong), "blinn_phong");
  EXPECT_EQ(word_of(kCullWords, CullMode::front), "front");
  EXPECT_EQ(word_of(kLightTypeWords, LightType::spot), "spot");
}

}  // namespace
}  // namespace glint::scene
