#include "render/lines_pass.h"

#include <algorithm>
#include <vector>

#include "glint/core/error.h"
#include "glint/core/parallel.h"
#include "glint/geom/edges.h"
#include "glint/raster/lines.h"
#include "glint/raster/outline.h"

namespace glint::render {

bool scene_has_lines(const Scene& scene) {
  for (const Object& o : scene.objects) {
    if (o.lines && (o.lines->outline || o.lines->any_edges())) return true;
  }
  return false;
}

bool scene_has_outlines(const Scene& scene) {
  for (const Object& o : scene.objects) {
    if (o.lines && o.lines->outline) return true;
  }
  return false;
}

namespace {

// The segments of object `oi`'s visible-candidate edges, in edge order.
void object_segments(const Scene& scene, const VisibleView& frame, size_t oi,
                     std::vector<geom::ClassifiedEdge>& edges,
                     std::vector<raster::LineSegment>& out) {
  out.clear();
  const Object& o = scene.objects[oi];
  if (!o.lines || !o.lines->any_edges() || !o.adjacency || !o.mesh) return;
  const LineSettings& s = *o.lines;
  // The eye in object space (geom/edges.h): the facing signs need no transformed normal.
  const mat4 inv = glm::inverse(o.model);
  geom::EdgeQuery q;
  q.view.orthographic = scene.camera.projection == Projection::orthographic;
  q.view.eye = vec3(inv * vec4(scene.camera.position, 1.0f));
  q.view.toward_eye = mat3(inv) * (scene.camera.position - scene.camera.look_at);
  q.silhouette = s.silhouette;
  q.boundary = s.boundary;
  q.crease_angle_deg = s.crease_deg;
  geom::classify_edges(*o.mesh, *o.adjacency, q, edges);
  const uint32_t ft = frame.first_triangle[oi], fv = frame.first_vertex[oi];
  for (const geom::ClassifiedEdge& c : edges) {
    const geom::Edge& e = o.adjacency->edges[c.edge];
    raster::LineSegment seg;
    if (!raster::project_segment(frame.clip[fv + e.v0], frame.clip[fv + e.v1], frame.width,
                                 frame.height, seg.a, seg.b))
      continue;
    seg.faces[0] = ft + e.face0;
    seg.faces[1] = e.face1 == geom::kNoFace ? raster::kEmptySample : ft + e.face1;
    out.push_back(seg);
  }
}

void draw_outlines(const Scene& scene, const VisibleView& frame, FloatImage& image) {
  const size_t n = scene.objects.size();
  std::vector<vec3> colors;  // distinct outline colours, in order of first use
  for (const Object& o : scene.objects) {
    if (!o.lines || !o.lines->outline) continue;
    if (std::find(colors.begin(), colors.end(), o.lines->color) == colors.end())
      colors.push_back(o.lines->color);
  }
  raster::OutlineParams params;
  params.orthographic = scene.camera.projection == Projection::orthographic;
  params.near_plane = scene.camera.near_plane;
  params.far_plane = scene.camera.far_plane;
  std::vector<uint8_t> enabled(n);
  std::vector<float> coverage;
  for (const vec3& color : colors) {
    for (size_t i = 0; i < n; ++i) {
      const auto& l = scene.objects[i].lines;
      enabled[i] = l && l->outline && l->color == color;
    }
    raster::OutlineInput in{frame.triangle_object, frame.face_normals, enabled};
    raster::outline_coverage(*frame.visibility, in, params, coverage);
    raster::composite_coverage(coverage, color, image);
  }
}

}  // namespace

void LinesPass::run(const Scene& scene, const VisibleView& frame, FloatImage& image) const {
  if (!frame.visibility) throw Error("the lines pass needs the frame's visibility buffer");
  draw_outlines(scene, frame, image);
  const size_t n = scene.objects.size();
  std::vector<std::vector<raster::LineSegment>> segments(n);
  par::enumerable_thread_specific<std::vector<geom::ClassifiedEdge>> edges;
  par::parallel_for(size_t(0), n, [&](size_t oi) {
    object_segments(scene, frame, oi, edges.local(), segments[oi]);
  });
  // One draw per distinct style, over the segments of every object with it, in object order.
  std::vector<bool> drawn(n, false);
  std::vector<raster::LineSegment> batch;
  for (size_t i = 0; i < n; ++i) {
    if (drawn[i] || segments[i].empty()) continue;
    const LineSettings& s = *scene.objects[i].lines;
    batch.clear();
    for (size_t j = i; j < n; ++j) {
      const auto& l = scene.objects[j].lines;
      if (drawn[j] || segments[j].empty() || l->width != s.width || l->color != s.color) continue;
      batch.insert(batch.end(), segments[j].begin(), segments[j].end());
      drawn[j] = true;
    }
    raster::LineStyle style;
    style.width = s.width;
    style.color = s.color;
    raster::draw_lines(batch, style, *frame.visibility, image);
  }
}

}  // namespace glint::render
