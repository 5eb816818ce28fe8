// load_gltf(): the document read and parsed (tinygltf_document.cpp), its required extensions
// checked, then materials, the node hierarchy and what the nodes carry converted by Loader.
#include "glint/io/gltf.h"

#include <fmt/format.h>

#include <array>

#include "io/gltf/document.h"
#include "io/gltf/loader.h"

namespace glint::io {
namespace gltf {
namespace {

// Required extensions glint can load: read here, or safe to ignore because they only change
// textures or shading terms glint does not model (the file still describes its geometry).
constexpr std::array<const char*, 16> kSupportedRequiredExtensions = {
    "KHR_lights_punctual",              // read: lights
    "KHR_mesh_quantization",            // read: normalized integer attributes
    "KHR_materials_emissive_strength",  // read: scales emissiveFactor
    "KHR_texture_transform",            // textures are ignored
    "KHR_texture_basisu",               // textures are ignored
    "EXT_texture_webp",                 // textures are ignored
    "KHR_materials_transmission",       // shading term glint does not model
    "KHR_materials_volume",             // shading term glint does not model
    "KHR_materials_ior",                // shading term glint does not model
    "KHR_materials_specular",           // shading term glint does not model
    "KHR_materials_sheen",              // shading term glint does not model
    "KHR_materials_clearcoat",          // shading term glint does not model
    "KHR_materials_iridescence",        // shading term glint does not model
    "KHR_materials_anisotropy",         // shading term glint does not model
    "KHR_materials_unlit",              // shading term glint does not model
    "KHR_materials_variants",           // the default material is used
};
}  // namespace

std::optional<GltfModel> Loader::run(const GltfLoadOptions& options) {
  const size_t errors_before = m_diags.error_count();
  check_required_extensions();
  read_materials();
  if (!check_hierarchy()) return std::nullopt;
  name_nodes();
  std::vector<int> roots;
  if (!select_roots(options, roots)) return std::nullopt;
  for (int r : roots) visit(r, m_root_parent_world, 0);
  if (m_skinned)
    m_reader.file_warning("skins are ignored: skinned meshes are drawn in their bind pose");
  if (m_textured > 0)
    m_reader.file_warning(fmt::format("textures are ignored ({}): only the factors are used",
                                      plural(m_textured, "textured material")));
  if (m_diags.error_count() > errors_before) return std::nullopt;
  return std::move(m_out);
}

void Loader::check_required_extensions() {
  for (const std::string& ext : m_doc.extensionsRequired) {
    bool known = false;
    for (const char* s : kSupportedRequiredExtensions) known = known || ext == s;
    if (known) continue;
    const bool compression = ext == "KHR_draco_mesh_compression" ||
                             ext == "EXT_meshopt_compression" || ext == "KHR_meshopt_compression";
    m_reader.error("extensionsRequired",
                   fmt::format("extension \"{}\" is required and glint does not support it{}", ext,
                               compression ? " (compressed geometry)" : ""));
  }
}

}  // namespace gltf

std::optional<GltfModel> load_gltf(const std::string& path, const GltfLoadOptions& options,
                                   FileLoc loc, Diagnostics& diags) {
  const std::optional<gltf::Document> doc = gltf::read_document(path, loc, diags);
  if (!doc) return std::nullopt;
  return gltf::Loader(*doc, path, loc, diags).run(options);
}

}  // namespace glint::io
