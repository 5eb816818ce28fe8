// The `sweep { ... }` block: read from the document's entries without the builder's
// parameter substitution (the block is written out: a parameter cannot choose the sweep that
// sets it), so that a sweep can know its parameters before it builds its first frame. The
// builder reads it the same way (build_sweep) for Scene::sweep and `glint check`.
#include "glint/scene/sweep_block.h"

#include <fmt/format.h>

#include <algorithm>

#include "glint/io/image_writer.h"
#include "scene/blocks.h"
#include "scene/build_context.h"
#include "scene/values.h"

namespace glint::scene {

namespace {

class SweepReader {
 public:
  SweepReader(std::vector<std::string> declared, const LoadOptions& options, std::string scene_path,
              Diagnostics& diags)
      : m_declared(std::move(declared)),
        m_options(options),
        m_scene_path(std::move(scene_path)),
        m_diags(diags) {}

  std::optional<SweepBlock> read(const ast::Entry& block) {
    const size_t errors = m_diags.error_count();
    SweepBlock out;
    out.loc = block.loc;
    if (block.block) {
      for (const ast::Entry& e : block.block->entries) entry(e, out);
    }
    if (!block.malformed && out.params.empty() && m_diags.error_count() == errors) {
      m_diags.error(block.loc, "a sweep block needs at least one parameter",
                    "add param NAME \"VALUES\", e.g. param shininess \"1:128:log8\"");
    }
    if (m_diags.error_count() > errors || block.malformed) return std::nullopt;
    return out;
  }

 private:
  void entry(const ast::Entry& e, SweepBlock& out) {
    if (e.malformed) return;
    if (e.key == "param") {
      param(e, out);
    } else if (e.key == "zip") {
      const ast::Value& v = e.values[0];
      if (!literal(v, e.key)) return;
      if (v.kind == ast::ValueKind::identifier && (v.text == "on" || v.text == "off")) {
        out.zip = v.text == "on";
      } else {
        m_diags.error(v.loc, fmt::format("\"zip\" expects on or off, found {}", describe(v)),
                      "zip on pairs the k-th values of every parameter; zip off (the default) "
                      "renders every combination");
      }
    } else if (e.key == "file" || e.key == "sheet" || e.key == "manifest") {
      std::optional<SweepText> t = path(e);
      if (!t) return;
      if (e.key == "file") out.file = std::move(*t);
      if (e.key == "sheet") out.sheet = std::move(*t);
      if (e.key == "manifest") out.manifests.push_back(std::move(*t));
    } else {
      // The parser's schema and this reader list the same keys; a new key must reach both.
      m_diags.error(e.loc, fmt::format("internal: sweep key \"{}\" has no reader", e.key));
    }
  }

  void param(const ast::Entry& e, SweepBlock& out) {
    const ast::Value& name = e.values[0];
    const ast::Value& values = e.values[1];
    if (!literal(name, e.key) || !literal(values, e.key)) return;
    if (name.kind != ast::ValueKind::identifier && name.kind != ast::ValueKind::string) {
      m_diags.error(name.loc,
                    fmt::format("\"param\" expects a parameter name, found {}", describe(name)),
                    "usage: param NAME \"VALUES\", e.g. param shininess \"1:128:log8\"");
      return;
    }
    bool ok = true;
    if (std::find(m_declared.begin(), m_declared.end(), name.text) == m_declared.end()) {
      const std::string best = suggest(name.text, m_declared);
      m_diags.error(name.loc, fmt::format("sweep names no parameter \"{}\"", name.text),
                    !best.empty() ? fmt::format("did you mean \"{}\"?", best)
                    : m_declared.empty()
                        ? std::string("the scene defines no parameters; "
                                      "declare one with param NAME = VALUE")
                        : fmt::format("the scene's parameters are: {}", quoted_list(m_declared)));
      ok = false;
    }
    for (const SweepBlockParam& p : out.params) {
      if (p.name != name.text) continue;
      m_diags.error(name.loc, fmt::format("parameter \"{}\" is swept twice", name.text),
                    fmt::format("give all its values in one list: param {} \"A,B,C\"", name.text));
      m_diags.note(p.loc, "first swept here");
      ok = false;
      break;
    }
    if (values.kind != ast::ValueKind::string) {
      m_diags.error(
          values.loc,
          fmt::format("\"param\" expects its values as a string, found {}", describe(values)),
          fmt::format("quote the values: param {} \"{}\"", name.text, value_text(values)));
      ok = false;
    }
    // Kept after an error too: a name given twice is reported at its second place either way.
    out.params.push_back({name.text, name.loc, text(values)});
    (void)ok;
  }

  // A string value that names a file to write: not empty and, unless allow_outside, under the
  // scene file's folder.
  std::optional<SweepText> path(const ast::Entry& e) {
    const ast::Value& v = e.values[0];
    if (!literal(v, e.key)) return std::nullopt;
    const char* usage = e.key == "file"    ? "file \"out/ball_{shininess}.png\""
                        : e.key == "sheet" ? "sheet \"out/ball_sheet.png\""
                                           : "manifest \"out/ball.csv\"";
    if (v.kind != ast::ValueKind::string) {
      m_diags.error(v.loc, fmt::format("\"{}\" expects a string, found {}", e.key, describe(v)),
                    fmt::format("usage: {}", usage));
      return std::nullopt;
    }
    if (v.text.empty()) {
      m_diags.error(v.loc, fmt::format("\"{}\" must not be empty", e.key),
                    fmt::format("usage: {}", usage));
      return std::nullopt;
    }
    if (e.key == "manifest") {
      const std::string ext = io::lowercase_extension(v.text);
      if (ext != ".csv" && ext != ".json") {
        m_diags.error(v.loc, fmt::format("manifest \"{}\" is neither .csv nor .json", v.text),
                      "a manifest is a CSV or a JSON file, chosen by its extension");
        return std::nullopt;
      }
    }
    if (!m_options.allow_outside) {
      if (const std::optional<std::string> outside = outside_scene_folder(v.text, m_scene_path)) {
        const char* flag = e.key == "file" ? "-o" : e.key == "sheet" ? "--sheet" : "--manifest";
        m_diags.error(v.loc,
                      fmt::format("sweep {} \"{}\" is outside the scene's folder (it resolves "
                                  "to \"{}\")",
                                  e.key, v.text, *outside),
                      fmt::format("a scene writes only under its own folder; give "
                                  "--allow-outside to let it write there, or use glint sweep {}",
                                  flag));
        return std::nullopt;
      }
    }
    return text(v);
  }

  // The block is written out: $parameters and expressions are refused with their own error.
  bool literal(const ast::Value& v, const std::string& key) {
    if (v.kind != ast::ValueKind::param_ref && v.kind != ast::ValueKind::expression) return true;
    m_diags.error(
        v.loc,
        fmt::format("\"{}\" in a sweep block cannot use {}", key,
                    v.kind == ast::ValueKind::param_ref ? "a $parameter" : "an expression"),
        "a sweep block is written out: the sweep sets the parameters, so they "
        "cannot choose the sweep");
    return false;
  }

  static SweepText text(const ast::Value& v) {
    return SweepText{v.text, v.loc, v.text_loc, v.escapes};
  }

  std::vector<std::string> m_declared;
  const LoadOptions& m_options;
  std::string m_scene_path;
  Diagnostics& m_diags;
};

const ast::Entry* sweep_entry(const ast::Document& doc) {
  for (const ast::Entry& e : doc.root.entries) {
    if (e.key == "sweep") return &e;
  }
  return nullptr;
}

}  // namespace

std::optional<SweepBlock> read_sweep_block(const ast::Document& doc, const LoadOptions& options,
                                           const SourceManager& sources, Diagnostics& diags) {
  const ast::Entry* e = sweep_entry(doc);
  if (!e) return std::nullopt;
  std::vector<std::string> declared;
  for (const ast::Entry& p : doc.root.entries) {
    if (p.key == "param" && !p.values.empty()) declared.push_back(p.values[0].text);
  }
  std::sort(declared.begin(), declared.end());
  declared.erase(std::unique(declared.begin(), declared.end()), declared.end());
  const std::string scene_path = doc.file < sources.file_count() ? sources.name(doc.file) : "";
  return SweepReader(std::move(declared), options, scene_path, diags).read(*e);
}

bool declares_sweep(const ast::Document& doc) {
  return sweep_entry(doc) != nullptr;
}

void build_sweep(const ast::Entry& block, BuildContext& cx) {
  cx.scene.sweep =
      SweepReader(cx.params.declared_names(), cx.options, cx.scene.source_path, cx.diags)
          .read(block);
}

}  // namespace glint::scene

namespace glint {

FileLoc SweepText::at(size_t offset, size_t length) const {
  ast::Value v;
  v.kind = ast::ValueKind::string;
  v.loc = loc;
  v.text = text;
  v.text_loc = text_loc;
  v.escapes = escapes;
  return scene::string_loc(v, offset, length);
}

}  // namespace glint
