#include "glint/parse/schema.h"

#include <array>

namespace glint::parse {

namespace {

using enum BlockRule;

constexpr std::array kImageKeys{
    KeySpec{"size", 2, none, nullptr, "size WIDTH HEIGHT"},
    KeySpec{"samples", 1, none, nullptr, "samples 1|4|16"},
    KeySpec{"background", 1, none, nullptr, "background [R G B]|none"},
};
constexpr BlockSchema kImage{"image", kImageKeys};

constexpr std::array kCameraKeys{
    KeySpec{"projection", 1, none, nullptr, "projection perspective|orthographic"},
    KeySpec{"position", 1, none, nullptr, "position [X Y Z]"},
    KeySpec{"look_at", 1, none, nullptr, "look_at [X Y Z]"},
    KeySpec{"up", 1, none, nullptr, "up [X Y Z]"},
    KeySpec{"fov", 1, none, nullptr, "fov ANGLE (e.g. fov 45deg)"},
    KeySpec{"height", 1, none, nullptr, "height NUMBER"},
    KeySpec{"near", 1, none, nullptr, "near NUMBER"},
    KeySpec{"far", 1, none, nullptr, "far NUMBER"},
    KeySpec{"gltf", 1, none, nullptr, "gltf \"ENTRY/CAMERA\""},
};
constexpr BlockSchema kCamera{"camera", kCameraKeys};

constexpr std::array kLightingKeys{
    KeySpec{"two_sided", 1, none, nullptr, "two_sided on|off"},
    KeySpec{"local_viewer", 1, none, nullptr, "local_viewer on|off"},
    KeySpec{"clamp", 1, none, nullptr, "clamp on|off"},
};
constexpr BlockSchema kLighting{"lighting", kLightingKeys};

constexpr std::array kLightKeys{
    KeySpec{"position", 1, none, nullptr, "position [X Y Z]"},
    KeySpec{"direction", 1, none, nullptr, "direction [X Y Z]"},
    KeySpec{"ambient", 1, none, nullptr, "ambient [R G B]"},
    KeySpec{"diffuse", 1, none, nullptr, "diffuse [R G B]"},
    KeySpec{"specular", 1, none, nullptr, "specular [R G B]"},
    KeySpec{"attenuation", 1, none, nullptr, "attenuation [CONSTANT LINEAR QUADRATIC]"},
    KeySpec{"cutoff", 1, none, nullptr, "cutoff ANGLE (e.g. cutoff 30deg)"},
    KeySpec{"exponent", 1, none, nullptr, "exponent NUMBER"},
    KeySpec{"range", 1, none, nullptr, "range DISTANCE"},
};
constexpr BlockSchema kLight{"light", kLightKeys};

#define GLINT_MATERIAL_KEYS                                                    \
  KeySpec{"ambient", 1, none, nullptr, "ambient [R G B]"},                     \
      KeySpec{"diffuse", 1, none, nullptr, "diffuse [R G B]"},                 \
      KeySpec{"specular", 1, none, nullptr, "specular [R G B]"},               \
      KeySpec{"emission", 1, none, nullptr, "emission [R G B]"},               \
      KeySpec{"shininess", 1, none, nullptr, "shininess NUMBER | [R G B]"},    \
      KeySpec{"warm", 1, none, nullptr, "warm [R G B]"},                       \
      KeySpec{"cool", 1, none, nullptr, "cool [R G B]"},                       \
      KeySpec{"k_blue", 1, none, nullptr, "k_blue NUMBER"},                    \
      KeySpec{"k_yellow", 1, none, nullptr, "k_yellow NUMBER"},                \
      KeySpec{"alpha", 1, none, nullptr, "alpha NUMBER"},                      \
      KeySpec{"beta", 1, none, nullptr, "beta NUMBER"},                        \
      KeySpec{"bands", 1, none, nullptr, "bands N"},                           \
      KeySpec{"thresholds", 1, none, nullptr, "thresholds [T ...]"}, KeySpec { \
    "palette", 1, none, nullptr, "palette [[R G B] ...]"                       \
  }

constexpr std::array kBackMaterialKeys{GLINT_MATERIAL_KEYS};
constexpr BlockSchema kBackMaterial{"back", kBackMaterialKeys};

constexpr std::array kMaterialKeys{
    GLINT_MATERIAL_KEYS,
    KeySpec{"back", 0, required, &kBackMaterial, "back { ... }"},
};
constexpr BlockSchema kMaterial{"material", kMaterialKeys};
#undef GLINT_MATERIAL_KEYS

constexpr std::array kHeightfieldKeys{
    KeySpec{"height", 1, none, nullptr, "height \"EXPRESSION in x and z\""},
    KeySpec{"subdiv", 1, none, nullptr, "subdiv N"},
    KeySpec{"image", 1, none, nullptr, "image \"PATH\""},
    KeySpec{"scale", 1, none, nullptr, "scale NUMBER"},
};
constexpr BlockSchema kHeightfield{"heightfield", kHeightfieldKeys};

constexpr std::array kMeshKeys{
    KeySpec{"positions", 1, none, nullptr, "positions [[X Y Z] ...]"},
    KeySpec{"indices", 1, none, nullptr, "indices [I J K ...]"},
    KeySpec{"normals", 1, none, nullptr, "normals [[X Y Z] ...]"},
    KeySpec{"weighting", 1, none, nullptr, "weighting uniform|area|angle"},
    KeySpec{"crease", 1, none, nullptr, "crease ANGLE"},
};
constexpr BlockSchema kMesh{"mesh", kMeshKeys};

constexpr std::array kLinesKeys{
    KeySpec{"silhouette", 1, none, nullptr, "silhouette on|off"},
    KeySpec{"crease", 1, none, nullptr, "crease ANGLE|off"},
    KeySpec{"boundary", 1, none, nullptr, "boundary on|off"},
    KeySpec{"width", 1, none, nullptr, "width PIXELS"},
    KeySpec{"color", 1, none, nullptr, "color [R G B]"},
    KeySpec{"outline", 1, none, nullptr, "outline on|off"},
};
constexpr BlockSchema kLines{"lines", kLinesKeys};

constexpr std::array kObjectKeys{
    KeySpec{"icosphere", 1, none, nullptr, "icosphere SUBDIV"},
    KeySpec{"sphere_normals", 1, none, nullptr, "sphere_normals averaged|exact"},
    KeySpec{"uv_sphere", 1, none, nullptr, "uv_sphere [SEGMENTS RINGS]"},
    KeySpec{"cube", 1, none, nullptr, "cube SUBDIV"},
    KeySpec{"plane", 1, none, nullptr, "plane SUBDIV"},
    KeySpec{"cylinder", 1, none, nullptr, "cylinder SEGMENTS"},
    KeySpec{"cone", 1, none, nullptr, "cone SEGMENTS"},
    KeySpec{"torus", 1, none, nullptr,
            "torus [MAJOR_SEGMENTS MINOR_SEGMENTS MAJOR_RADIUS MINOR_RADIUS]"},
    KeySpec{"heightfield", 0, required, &kHeightfield,
            "heightfield { height \"EXPR\" subdiv N | image \"PATH\" }"},
    KeySpec{"mesh", 0, required, &kMesh, "mesh { positions [...] indices [...] }"},
    KeySpec{"translate", 1, none, nullptr, "translate [X Y Z]", true},
    KeySpec{"rotate", 2, none, nullptr, "rotate ANGLE [X Y Z]", true},
    KeySpec{"scale", 1, none, nullptr, "scale S | [SX SY SZ]", true},
    KeySpec{"matrix", 1, none, nullptr, "matrix [16 numbers, column-major]", true},
    KeySpec{"material", 1, instead, &kMaterial, "material NAME | material { ... }"},
    KeySpec{"shading", 1, none, nullptr,
            "shading flat|flat_provoking|gouraud|phong|blinn_phong|gooch|cel"},
    KeySpec{"cull", 1, none, nullptr, "cull none|back|front"},
    KeySpec{"normals", 1, none, nullptr, "normals normalize|rescale|none"},
    KeySpec{"lines", 0, required, &kLines, "lines { ... }"},
    KeySpec{"lights", 1, none, nullptr, "lights [LIGHT ...]", false, true},
};
constexpr BlockSchema kObject{"object", kObjectKeys};

constexpr std::array kGltfOverrideKeys{
    KeySpec{"material", 1, instead, &kMaterial, "material NAME | material { ... }"},
    KeySpec{"shading", 1, none, nullptr,
            "shading flat|flat_provoking|gouraud|phong|blinn_phong|gooch|cel"},
    KeySpec{"cull", 1, none, nullptr, "cull none|back|front"},
    KeySpec{"lines", 0, required, &kLines, "lines { ... }"},
};
constexpr BlockSchema kGltfOverride{"override", kGltfOverrideKeys};

constexpr std::array kGltfKeys{
    KeySpec{"scene", 1, none, nullptr, "scene \"GLTF SCENE NAME\""},
    KeySpec{"node", 1, none, nullptr, "node \"GLTF NODE NAME\""},
    KeySpec{"translate", 1, none, nullptr, "translate [X Y Z]", true},
    KeySpec{"rotate", 2, none, nullptr, "rotate ANGLE [X Y Z]", true},
    KeySpec{"scale", 1, none, nullptr, "scale S | [SX SY SZ]", true},
    KeySpec{"matrix", 1, none, nullptr, "matrix [16 numbers, column-major]", true},
    KeySpec{"material", 1, instead, &kMaterial, "material NAME | material { ... }"},
    KeySpec{"shading", 1, none, nullptr,
            "shading flat|flat_provoking|gouraud|phong|blinn_phong|gooch|cel"},
    KeySpec{"cull", 1, none, nullptr, "cull none|back|front"},
    KeySpec{"lines", 0, required, &kLines, "lines { ... }"},
    KeySpec{"crease", 1, none, nullptr, "crease ANGLE"},
    KeySpec{"lights", 1, none, nullptr, "lights on|off"},
    KeySpec{"light_scale", 1, none, nullptr, "light_scale NUMBER"},
    KeySpec{"override", 1, required, &kGltfOverride, "override \"OBJECT GLOB\" { ... }", true},
    KeySpec{"override_material", 1, required, &kGltfOverride,
            "override_material \"GLTF MATERIAL GLOB\" { ... }", true},
};
constexpr BlockSchema kGltf{"gltf", kGltfKeys};

constexpr std::array kOutputKeys{
    KeySpec{"file", 1, none, nullptr, "file \"PATH\""},
    KeySpec{"colorspace", 1, none, nullptr, "colorspace \"NAME\""},
    KeySpec{"display", 1, none, nullptr, "display \"NAME\""},
    KeySpec{"view", 1, none, nullptr, "view \"NAME\""},
    KeySpec{"bit_depth", 1, none, nullptr, "bit_depth 8|16|32"},
};
constexpr BlockSchema kOutput{"output", kOutputKeys};

constexpr std::array kSweepKeys{
    KeySpec{"param", 2, none, nullptr, "param NAME \"VALUES\"", true},
    KeySpec{"zip", 1, none, nullptr, "zip on|off"},
    KeySpec{"file", 1, none, nullptr, "file \"PATTERN\""},
    KeySpec{"sheet", 1, none, nullptr, "sheet \"PATH\""},
    KeySpec{"manifest", 1, none, nullptr, "manifest \"PATH.csv|PATH.json\"", true},
};
constexpr BlockSchema kSweep{"sweep", kSweepKeys};

// The body of `repeat NAME FROM..TO { ... }`: the entries that may differ by a value.
extern const BlockSchema kRepeat;
constexpr std::array kRepeatKeys{
    KeySpec{"light", 2, required, &kLight, "light NAME point|directional|spot { ... }", true},
    KeySpec{"material", 1, required, &kMaterial, "material NAME { ... }", true},
    KeySpec{"object", 1, required, &kObject, "object NAME { ... }", true},
    KeySpec{"repeat", 3, required, &kRepeat, "repeat NAME FROM..TO { ... }", true},
};
constexpr BlockSchema kRepeat{"repeat", kRepeatKeys};

constexpr std::array kRootKeys{
    KeySpec{"glint", 1, none, nullptr, "glint 1"},
    KeySpec{"param", 1, none, nullptr, "param NAME = VALUE", true},
    KeySpec{"include", 1, none, nullptr, "include \"PATH\"", true},
    KeySpec{"image", 0, required, &kImage, "image { ... }"},
    KeySpec{"camera", 0, required, &kCamera, "camera { ... }"},
    KeySpec{"ambient", 1, none, nullptr, "ambient [R G B]"},
    KeySpec{"lighting", 0, required, &kLighting, "lighting { ... }"},
    KeySpec{"light", 2, required, &kLight, "light NAME point|directional|spot { ... }", true},
    KeySpec{"material", 1, required, &kMaterial, "material NAME { ... }", true},
    KeySpec{"object", 1, required, &kObject, "object NAME { ... }", true},
    KeySpec{"output", 0, required, &kOutput, "output { ... }"},
    KeySpec{"sweep", 0, required, &kSweep, "sweep { param NAME \"VALUES\" ... }"},
    KeySpec{"gltf", 2, required, &kGltf, "gltf NAME \"PATH\" { ... }", true},
    KeySpec{"lines", 0, required, &kLines, "lines { ... }"},
    KeySpec{"repeat", 3, required, &kRepeat, "repeat NAME FROM..TO { ... }", true},
};
constexpr BlockSchema kRoot{"top level", kRootKeys};

// GL's names for the lighting state (glLightfv, glMaterialfv, glLightModelfv) that glint
// spells otherwise or splits differently; the ones glint spells the same (GL_DIFFUSE) only
// count with their GL_ prefix.
constexpr std::array kGlKeyNames{
    GlKeyName{"GL_POSITION", "position", "light blocks"},
    GlKeyName{"GL_SPOT_DIRECTION", "direction", "light blocks"},
    GlKeyName{"GL_SPOT_CUTOFF", "cutoff", "light blocks"},
    GlKeyName{"GL_SPOT_EXPONENT", "exponent", "light blocks"},
    GlKeyName{"GL_CONSTANT_ATTENUATION", "attenuation", "light blocks",
              "attenuation [CONSTANT LINEAR QUADRATIC] sets all three"},
    GlKeyName{"GL_LINEAR_ATTENUATION", "attenuation", "light blocks",
              "attenuation [CONSTANT LINEAR QUADRATIC] sets all three"},
    GlKeyName{"GL_QUADRATIC_ATTENUATION", "attenuation", "light blocks",
              "attenuation [CONSTANT LINEAR QUADRATIC] sets all three"},
    GlKeyName{"GL_AMBIENT", "ambient", "light and material blocks"},
    GlKeyName{"GL_DIFFUSE", "diffuse", "light and material blocks"},
    GlKeyName{"GL_SPECULAR", "specular", "light and material blocks"},
    GlKeyName{"GL_EMISSION", "emission", "material blocks"},
    GlKeyName{"GL_SHININESS", "shininess", "material blocks"},
    GlKeyName{"GL_LIGHT_MODEL_AMBIENT", "ambient", "the top level"},
    GlKeyName{"GL_LIGHT_MODEL_TWO_SIDE", "two_sided", "the lighting block"},
    GlKeyName{"GL_LIGHT_MODEL_LOCAL_VIEWER", "local_viewer", "the lighting block"},
};

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

}  // namespace

const GlKeyName* gl_key_name(std::string_view word) {
  constexpr std::string_view kPrefix = "GL_";
  const bool prefixed =
      word.size() > kPrefix.size() && equal_ignoring_case(word.substr(0, kPrefix.size()), kPrefix);
  for (const GlKeyName& g : kGlKeyNames) {
    if (prefixed ? equal_ignoring_case(word, g.gl)
                 : equal_ignoring_case(word, g.gl.substr(kPrefix.size())) &&
                       !equal_ignoring_case(word, g.key)) {
      return &g;
    }
  }
  return nullptr;
}

const KeySpec* BlockSchema::find(std::string_view key) const {
  for (const KeySpec& k : keys) {
    if (k.key == key) return &k;
  }
  return nullptr;
}

std::vector<std::string> BlockSchema::key_names() const {
  std::vector<std::string> names;
  for (const KeySpec& k : keys) {
    if (k.key != "glint") names.emplace_back(k.key);
  }
  return names;
}

const BlockSchema& root_schema() {
  return kRoot;
}

}  // namespace glint::parse
