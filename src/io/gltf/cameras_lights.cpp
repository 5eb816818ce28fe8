// glTF cameras (glTF 2.0 §3.10) and KHR_lights_punctual lights, placed by their nodes' world
// matrices and checked (field of view, clip planes, cone angles, finite colours).
#include <fmt/format.h>

#include <cmath>

#include "io/gltf/loader.h"

namespace glint::io::gltf {

void Loader::add_camera(int index, const Node& n, const mat4& world) {
  const std::string where = fmt::format("nodes[{}].camera", index);
  if (n.camera < 0 || size_t(n.camera) >= m_doc.cameras.size()) {
    m_reader.error(where, fmt::format("camera {} does not exist (the file has {})", n.camera,
                                      plural(m_doc.cameras.size(), "camera")));
    return;
  }
  const Camera& src = m_doc.cameras[size_t(n.camera)];
  const std::string cw = fmt::format("cameras[{}]", n.camera);
  GltfCamera c;
  c.name = src.name.empty() ? m_segment[size_t(index)] : src.name;
  c.world = world;
  c.node = index;
  if (src.type == "perspective") {
    c.yfov = float(src.yfov);
    c.aspect_ratio = float(src.aspectRatio);
    c.znear = float(src.znear);
    c.zfar = float(src.zfar);
    if (!(c.yfov > 0.0f && c.yfov < 3.14159265f)) {
      m_reader.error(cw, fmt::format("yfov {} must be between 0 and pi", c.yfov));
      return;
    }
    if (!(c.znear > 0.0f) || !(c.zfar == 0.0f || c.zfar > c.znear)) {
      m_reader.error(
          cw, fmt::format("znear {} and zfar {} must satisfy 0 < znear < zfar", c.znear, c.zfar));
      return;
    }
  } else if (src.type == "orthographic") {
    c.perspective = false;
    c.xmag = float(src.xmag);
    c.ymag = float(src.ymag);
    c.znear = float(src.ortho_znear);
    c.zfar = float(src.ortho_zfar);
    if (!(c.ymag != 0.0f && std::isfinite(c.ymag)) || !(c.znear >= 0.0f) || !(c.zfar > c.znear) ||
        !std::isfinite(c.zfar)) {
      m_reader.error(cw, fmt::format("orthographic ymag {}, znear {}, zfar {} must satisfy "
                                     "ymag != 0 and 0 <= znear < zfar",
                                     c.ymag, c.znear, c.zfar));
      return;
    }
  } else {
    m_reader.error(cw, fmt::format("unknown camera type \"{}\"", src.type));
    return;
  }
  m_out.cameras.push_back(std::move(c));
}

void Loader::add_light(int index, const Node& n, const mat4& world) {
  const std::string where = fmt::format("nodes[{}].extensions.KHR_lights_punctual", index);
  if (!n.light) {
    m_reader.error(where, "has no light index");
    return;
  }
  const int li = *n.light;
  if (li < 0 || size_t(li) >= m_doc.lights.size()) {
    m_reader.error(where, fmt::format("light {} does not exist (the file has {})", li,
                                      plural(m_doc.lights.size(), "light")));
    return;
  }
  const Light& src = m_doc.lights[size_t(li)];
  const std::string lw = fmt::format("extensions.KHR_lights_punctual.lights[{}]", li);
  GltfLight l;
  l.name = src.name.empty() ? m_segment[size_t(index)] : src.name;
  l.node = index;
  if (src.type == "directional") {
    l.type = GltfLightType::directional;
  } else if (src.type == "point") {
    l.type = GltfLightType::point;
  } else if (src.type == "spot") {
    l.type = GltfLightType::spot;
  } else {
    m_reader.error(lw, fmt::format("unknown light type \"{}\"", src.type));
    return;
  }
  if (!src.color.empty()) {
    if (src.color.size() != 3 || !all_finite(src.color) || src.color[0] < 0 || src.color[1] < 0 ||
        src.color[2] < 0) {
      m_reader.error(lw, "color must be 3 finite numbers, none negative");
      return;
    }
    l.color = vec3(float(src.color[0]), float(src.color[1]), float(src.color[2]));
  }
  l.intensity = float(src.intensity);
  l.range = float(src.range);
  if (!(l.intensity >= 0.0f) || !std::isfinite(l.intensity)) {
    m_reader.error(lw, fmt::format("intensity {} must be a finite number >= 0", l.intensity));
    return;
  }
  if (!(l.range >= 0.0f) || !std::isfinite(l.range)) {
    m_reader.error(lw, fmt::format("range {} must be a finite number > 0", l.range));
    return;
  }
  if (l.type == GltfLightType::spot) {
    l.inner_cone = float(src.innerConeAngle);
    l.outer_cone = float(src.outerConeAngle);
    constexpr float kHalfPi = 1.57079632679489662f;
    if (!(l.inner_cone >= 0.0f && l.inner_cone < l.outer_cone && l.outer_cone <= kHalfPi)) {
      m_reader.error(lw, fmt::format("cone angles {} and {} must satisfy "
                                     "0 <= innerConeAngle < outerConeAngle <= pi/2",
                                     l.inner_cone, l.outer_cone));
      return;
    }
  }
  l.position = vec3(world * vec4(0.0f, 0.0f, 0.0f, 1.0f));
  const vec3 d = vec3(world * vec4(0.0f, 0.0f, -1.0f, 0.0f));
  const float len = glm::length(d);
  if (!(len > 0.0f) || !std::isfinite(len)) {
    m_reader.error(where, "the node's transform collapses the light's direction");
    return;
  }
  l.direction = d / len;
  m_out.lights.push_back(std::move(l));
}

}  // namespace glint::io::gltf
