// The node hierarchy (glTF 2.0 §3.5): checked to be a forest, each node named for messages
// and object names, the scene or node to load selected, and walked depth first with each
// node's matrix or TRS composed into its world matrix; each node's mesh, camera and light
// are handed to primitives.cpp and cameras_lights.cpp.
#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "io/gltf/loader.h"

namespace glint::io::gltf {

// Children in range, one parent each: the hierarchy is a forest, so walking it from the
// roots terminates (glTF 2.0 §3.5.3).
bool Loader::check_hierarchy() {
  const size_t n = m_doc.nodes.size();
  m_parent.assign(n, -1);
  bool ok = true;
  for (size_t i = 0; i < n; ++i) {
    const auto& children = m_doc.nodes[i].children;
    for (size_t k = 0; k < children.size(); ++k) {
      const int c = children[k];
      const std::string where = fmt::format("nodes[{}].children[{}]", i, k);
      if (c < 0 || size_t(c) >= n) {
        m_reader.error(
            where, fmt::format("node {} does not exist (the file has {})", c, plural(n, "node")));
        ok = false;
      } else if (size_t(c) == i) {
        m_reader.error(where, "a node cannot be its own child");
        ok = false;
      } else if (m_parent[size_t(c)] >= 0) {
        m_reader.error(where, fmt::format("nodes[{}] is already a child of nodes[{}]", c,
                                          m_parent[size_t(c)]));
        ok = false;
      } else {
        m_parent[size_t(c)] = int(i);
      }
    }
  }
  return ok;
}

void Loader::name_nodes() {
  std::map<std::string, int> uses;
  for (const auto& node : m_doc.nodes)
    if (!node.name.empty()) ++uses[node.name];
  m_segment.resize(m_doc.nodes.size());
  for (size_t i = 0; i < m_doc.nodes.size(); ++i) {
    const std::string& name = m_doc.nodes[i].name;
    m_segment[i] = name.empty()     ? fmt::format("nodes[{}]", i)
                   : uses[name] > 1 ? fmt::format("{}[{}]", name, i)
                                    : name;
  }
}

bool Loader::select_roots(const GltfLoadOptions& options, std::vector<int>& roots) {
  std::vector<int> scene_nodes;
  std::string scene_where;
  if (!options.scene.empty()) {
    std::vector<std::string> names;
    int found = -1;
    for (size_t i = 0; i < m_doc.scenes.size(); ++i) {
      names.push_back(m_doc.scenes[i].name);
      if (m_doc.scenes[i].name == options.scene && found < 0) found = int(i);
    }
    if (found < 0) {
      const std::string near = suggest(options.scene, names);
      m_reader.error_at(options.scene_loc, "scenes",
                        fmt::format("no scene is named \"{}\"{}", options.scene,
                                    near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
      return false;
    }
    scene_nodes = m_doc.scenes[size_t(found)].nodes;
    scene_where = fmt::format("scenes[{}]", found);
  } else if (!m_doc.scenes.empty()) {
    int s = m_doc.defaultScene;
    if (s < 0 || size_t(s) >= m_doc.scenes.size()) {
      if (s >= 0) {
        m_reader.error("scene", fmt::format("scene {} does not exist (the file has {})", s,
                                            plural(m_doc.scenes.size(), "scene")));
        return false;
      }
      s = 0;
    }
    scene_nodes = m_doc.scenes[size_t(s)].nodes;
    scene_where = fmt::format("scenes[{}]", s);
  } else {
    // No scene: glTF leaves it to the application; glint draws every root node.
    for (size_t i = 0; i < m_doc.nodes.size(); ++i)
      if (m_parent[i] < 0) scene_nodes.push_back(int(i));
    scene_where = "nodes";
  }
  for (size_t k = 0; k < scene_nodes.size(); ++k) {
    const int r = scene_nodes[k];
    const std::string where = fmt::format("{}.nodes[{}]", scene_where, k);
    if (r < 0 || size_t(r) >= m_doc.nodes.size()) {
      m_reader.error(where, fmt::format("node {} does not exist (the file has {})", r,
                                        plural(m_doc.nodes.size(), "node")));
      return false;
    }
    if (m_parent[size_t(r)] >= 0) {
      m_reader.error(where, fmt::format("nodes[{}] is not a root: it is a child of nodes[{}]", r,
                                        m_parent[size_t(r)]));
      return false;
    }
  }
  if (options.node.empty()) {
    roots = scene_nodes;
    return true;
  }
  // A node by name: it must be unique and inside the selected scene.
  std::vector<int> matches;
  std::vector<std::string> names;
  for (size_t i = 0; i < m_doc.nodes.size(); ++i) {
    names.push_back(m_doc.nodes[i].name);
    if (m_doc.nodes[i].name == options.node) matches.push_back(int(i));
  }
  if (matches.empty()) {
    const std::string near = suggest(options.node, names);
    m_reader.error_at(options.node_loc, "nodes",
                      fmt::format("no node is named \"{}\"{}", options.node,
                                  near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
    return false;
  }
  if (matches.size() > 1) {
    m_reader.error_at(options.node_loc, "nodes",
                      fmt::format("{} nodes are named \"{}\" (nodes[{}] and nodes[{}] "
                                  "first); name one that is unique",
                                  matches.size(), options.node, matches[0], matches[1]));
    return false;
  }
  // Walk up to its root (the forest check bounds the walk), composing the ancestors.
  const int node = matches[0];
  std::vector<int> chain;
  for (int p = m_parent[size_t(node)]; p >= 0 && chain.size() <= m_doc.nodes.size();
       p = m_parent[size_t(p)])
    chain.push_back(p);
  const int root = chain.empty() ? node : chain.back();
  bool in_scene = false;
  for (int r : scene_nodes) in_scene = in_scene || r == root;
  if (!in_scene || chain.size() > m_doc.nodes.size()) {
    m_reader.error_at(options.node_loc, fmt::format("nodes[{}]", node),
                      fmt::format("node \"{}\" is not in {}", options.node, scene_where));
    return false;
  }
  mat4 world(1.0f);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    m_root_path.push_back(m_segment[size_t(*it)]);
    mat4 local;
    if (!local_matrix(*it, local)) return false;
    world = world * local;
  }
  m_root_parent_world = world;
  roots = {node};
  return true;
}

bool Loader::local_matrix(int index, mat4& out) {
  const Node& n = m_doc.nodes[size_t(index)];
  const std::string where = fmt::format("nodes[{}]", index);
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16 || !all_finite(n.matrix)) {
      m_reader.error(where, "matrix must be 16 finite numbers");
      return false;
    }
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) out[c][r] = float(n.matrix[size_t(4 * c + r)]);
    return true;
  }
  vec3 t(0.0f), s(1.0f);
  glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
  if (!n.translation.empty()) {
    if (n.translation.size() != 3 || !all_finite(n.translation)) {
      m_reader.error(where, "translation must be 3 finite numbers");
      return false;
    }
    t = vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]));
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3 || !all_finite(n.scale)) {
      m_reader.error(where, "scale must be 3 finite numbers");
      return false;
    }
    s = vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2]));
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4 || !all_finite(n.rotation)) {
      m_reader.error(where, "rotation must be 4 finite numbers (a quaternion x y z w)");
      return false;
    }
    // glTF stores x y z w; glm's constructor takes w first.
    q = glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]),
                  float(n.rotation[2]));
    const float len = glm::length(q);
    if (!(len > 0.0f)) {
      m_reader.error(where, "rotation is the zero quaternion");
      return false;
    }
    q = q / len;  // glTF requires unit quaternions; exporters round
  }
  out = glm::translate(mat4(1.0f), t) * glm::mat4_cast(q) * glm::scale(mat4(1.0f), s);
  return true;
}

void Loader::visit(int index, const mat4& parent_world, size_t depth) {
  if (depth >= kMaxGltfNodeDepth) {
    m_reader.error(fmt::format("nodes[{}]", index),
                   fmt::format("the node hierarchy is deeper than {} levels", kMaxGltfNodeDepth));
    return;
  }
  if (m_diags.at_cap()) return;
  const Node& n = m_doc.nodes[size_t(index)];
  mat4 local;
  if (!local_matrix(index, local)) return;
  const mat4 world = parent_world * local;
  m_path.push_back(m_segment[size_t(index)]);
  if (n.mesh >= 0 || n.mesh < -1) add_mesh(index, n, world);
  if (n.camera != -1) add_camera(index, n, world);
  if (n.lights_punctual) add_light(index, n, world);
  for (int c : n.children) visit(c, world, depth + 1);
  m_path.pop_back();
}

std::vector<std::string> Loader::full_path() const {
  std::vector<std::string> p = m_root_path;
  p.insert(p.end(), m_path.begin(), m_path.end());
  return p;
}

}  // namespace glint::io::gltf
