// The words of each enumerated key, one `{word, enum}` row per value: the builder matches
// words through these tables (never by position in a list), its "expected one of" hints list
// them in this order, and a test (tests/unit/scene/enum_words_test.cpp) holds the schema's
// usage strings (parse/schema.cpp) to the same words.
#pragma once

#include <array>
#include <string_view>

#include "glint/geom/normals.h"
#include "glint/geom/primitives.h"
#include "glint/scene/scene.h"

namespace glint::scene {

template <typename E>
struct EnumWord {
  std::string_view word;
  E value;
};

// For `choice()`: the name of the set in messages and the key the words belong to.
template <typename E, size_t N>
struct EnumTable {
  std::string_view key;   // "shading"
  std::string_view what;  // "shading model": `unknown shading model "x"`
  std::array<EnumWord<E>, N> words;
};

template <typename E, size_t N>
constexpr std::string_view word_of(const EnumTable<E, N>& table, E value) {
  for (const EnumWord<E>& w : table.words) {
    if (w.value == value) return w.word;
  }
  return {};
}

inline constexpr EnumTable<ShadingModel, 7> kShadingWords{
    "shading",
    "shading model",
    {{{"flat", ShadingModel::flat},
      {"flat_provoking", ShadingModel::flat_provoking},
      {"gouraud", ShadingModel::gouraud},
      {"phong", ShadingModel::phong},
      {"blinn_phong", ShadingModel::blinn_phong},
      {"gooch", ShadingModel::gooch},
      {"cel", ShadingModel::cel}}}};

inline constexpr EnumTable<LightType, 3> kLightTypeWords{"light",
                                                         "light type",
                                                         {{{"point", LightType::point},
                                                           {"directional", LightType::directional},
                                                           {"spot", LightType::spot}}}};

inline constexpr EnumTable<CullMode, 3> kCullWords{
    "cull",
    "cull mode",
    {{{"none", CullMode::none}, {"back", CullMode::back}, {"front", CullMode::front}}}};

inline constexpr EnumTable<NormalsPolicy, 3> kNormalsWords{
    "normals",
    "normals policy",
    {{{"normalize", NormalsPolicy::normalize},
      {"rescale", NormalsPolicy::rescale},
      {"none", NormalsPolicy::none}}}};

inline constexpr EnumTable<Projection, 2> kProjectionWords{
    "projection",
    "projection",
    {{{"perspective", Projection::perspective}, {"orthographic", Projection::orthographic}}}};

inline constexpr EnumTable<geom::NormalWeighting, 3> kWeightingWords{
    "weighting",
    "normal weighting",
    {{{"uniform", geom::NormalWeighting::uniform},
      {"area", geom::NormalWeighting::area},
      {"angle", geom::NormalWeighting::angle}}}};

inline constexpr EnumTable<geom::SphereNormals, 2> kSphereNormalsWords{
    "sphere_normals",
    "sphere normals mode",
    {{{"averaged", geom::SphereNormals::averaged}, {"exact", geom::SphereNormals::exact}}}};

}  // namespace glint::scene
