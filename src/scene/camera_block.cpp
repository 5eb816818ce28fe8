// The `camera { ... }` block.
#include <fmt/format.h>

#include "scene/blocks.h"
#include "scene/entry_reader.h"

namespace glint::scene {

namespace {

// Two directions closer than this (|cross| of unit vectors) count as parallel.
constexpr float kParallelEpsilon = 1e-6f;

}  // namespace

void build_camera(const ast::Entry& block, BuildContext& cx) {
  Camera& c = cx.scene.camera;
  Values& val = cx.values;
  EntryReader r(block, cx);
  const ast::Entry* fov = nullptr;
  const ast::Entry* height = nullptr;
  FileLoc near_loc = block.loc, far_loc = block.loc, up_loc = block.loc, look_loc = block.loc;
  bool far_given = false;
  bool planes_ok = true;
  bool ok = true;
  auto track = [&](auto opt, auto& out) {
    if (opt) {
      out = *opt;
    } else {
      ok = false;
    }
  };
  const ast::Entry* gltf = r.find("gltf");
  for (const ast::Entry& e : r.entries()) {
    auto v = r.value(e);
    if (!v) {
      ok = false;
      continue;
    }
    if (gltf && &e != gltf) {
      cx.diags.error(e.loc,
                     fmt::format("\"{}\" cannot be combined with \"gltf\": the glTF camera "
                                 "gives the whole view",
                                 e.key),
                     "remove one of them");
      ok = false;
      continue;
    }
    if (e.key == "gltf") {
      if (auto n = val.string_value(*v, "gltf")) cx.gltf_camera = PendingCamera{*n, v->loc};
      continue;
    }
    if (e.key == "projection") {
      set(val.choice(*v, kProjectionWords), c.projection);
    } else if (e.key == "position") {
      track(val.vector3(*v, "position", false), c.position);
    } else if (e.key == "look_at") {
      look_loc = v->loc;
      track(val.vector3(*v, "look_at", false), c.look_at);
    } else if (e.key == "up") {
      up_loc = v->loc;
      track(val.nonzero_direction(*v, "up"), c.up);
    } else if (e.key == "fov") {
      fov = &e;
      auto a = val.angle_deg(*v, "fov");
      if (a && !(*a > 0.0 && *a < 180.0)) {
        cx.diags.error(v->loc, fmt::format("\"fov\" must be between 0deg and 180deg "
                                           "(exclusive), found {}",
                                           v->text));
      } else if (a) {
        c.fov_y_deg = float(*a);
      }
    } else if (e.key == "height") {
      height = &e;
      auto h = val.positive(*v, "height");
      if (h) c.ortho_height = float(*h);
    } else if (e.key == "near") {
      near_loc = v->loc;
      auto n = val.positive(*v, "near");
      if (n) {
        c.near_plane = float(*n);
      } else {
        planes_ok = false;
      }
    } else if (e.key == "far") {
      far_loc = v->loc;
      far_given = true;
      auto f = val.number(*v, "far");
      if (f) {
        c.far_plane = float(*f);
      } else {
        planes_ok = false;
      }
    }
  }
  r.finish();
  // The projection decides which of fov and height applies; the other is an error rather
  // than a warning, since it shows the projection is not the one the author meant.
  if (fov && c.projection == Projection::orthographic) {
    cx.diags.error(fov->loc, "\"fov\" applies to perspective cameras; this one is orthographic",
                   "an orthographic camera takes height (the view height in world units)");
  }
  if (height && c.projection == Projection::perspective) {
    cx.diags.error(height->loc,
                   "\"height\" applies to orthographic cameras; this one is perspective",
                   "add `projection orthographic`, or use fov for a perspective camera");
  }
  if (planes_ok && !(c.far_plane > c.near_plane)) {
    cx.diags.error(far_given ? far_loc : near_loc,
                   fmt::format("\"far\" ({}) must be greater than \"near\" ({})",
                               fmt_num(c.far_plane), fmt_num(c.near_plane)),
                   far_given ? "" : "far defaults to 100");
  }
  if (!ok) return;
  const vec3 view = c.look_at - c.position;
  if (glm::length(view) == 0.0f) {
    cx.diags.error(look_loc, "the camera's look_at equals its position",
                   "the view direction is look_at - position");
    return;
  }
  if (glm::length(glm::cross(glm::normalize(view), glm::normalize(c.up))) < kParallelEpsilon) {
    cx.diags.error(up_loc, "the camera's up vector is parallel to its view direction",
                   "choose an up vector that is not along look_at - position");
  }
}

}  // namespace glint::scene
