// glTF materials (glTF 2.0 §3.9) as GltfMaterial: the PBR factors checked, emissiveFactor
// scaled by KHR_materials_emissive_strength, texture slots only noted (glint does not
// texture).
#include <fmt/format.h>

#include <cmath>

#include "io/gltf/loader.h"

namespace glint::io::gltf {

void Loader::read_materials() {
  for (size_t i = 0; i < m_doc.materials.size(); ++i) {
    const Material& src = m_doc.materials[i];
    const std::string where = fmt::format("materials[{}]", i);
    GltfMaterial m;
    m.name = src.name.empty() ? where : src.name;
    if (src.baseColorFactor.size() == 4 && all_finite(src.baseColorFactor))
      m.base_color = vec4(float(src.baseColorFactor[0]), float(src.baseColorFactor[1]),
                          float(src.baseColorFactor[2]), float(src.baseColorFactor[3]));
    else
      m_reader.error(where, "baseColorFactor must be 4 finite numbers");
    m.metallic = float(src.metallicFactor);
    m.roughness = float(src.roughnessFactor);
    if (!(m.metallic >= 0.0f && m.metallic <= 1.0f))
      m_reader.error(where, fmt::format("metallicFactor {} is outside [0, 1]", m.metallic));
    if (!(m.roughness >= 0.0f && m.roughness <= 1.0f))
      m_reader.error(where, fmt::format("roughnessFactor {} is outside [0, 1]", m.roughness));
    if (src.emissiveFactor.size() == 3 && all_finite(src.emissiveFactor))
      m.emissive = vec3(float(src.emissiveFactor[0]), float(src.emissiveFactor[1]),
                        float(src.emissiveFactor[2]));
    else if (!src.emissiveFactor.empty())
      m_reader.error(where, "emissiveFactor must be 3 finite numbers");
    // KHR_materials_emissive_strength: a strength that is not a finite number >= 0 is ignored.
    if (src.emissive_strength && std::isfinite(*src.emissive_strength) &&
        *src.emissive_strength >= 0)
      m.emissive *= float(*src.emissive_strength);
    m.double_sided = src.doubleSided;
    m.textured = src.baseColorTexture >= 0 || src.metallicRoughnessTexture >= 0 ||
                 src.normalTexture >= 0 || src.occlusionTexture >= 0 || src.emissiveTexture >= 0;
    m.emissive_textured = src.emissiveTexture >= 0;
    if (m.textured) ++m_textured;
    m_out.materials.push_back(std::move(m));
  }
}

}  // namespace glint::io::gltf
