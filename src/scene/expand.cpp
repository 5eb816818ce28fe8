#include "glint/scene/expand.h"

#include <fmt/format.h>

#include <filesystem>
#include <set>
#include <vector>

#include "glint/parse/format.h"
#include "glint/scene/load.h"
#include "scene/build_context.h"
#include "scene/params.h"

namespace glint::scene {

namespace {

namespace fs = std::filesystem;

using ast::Entry;
using ast::Value;
using ast::ValueKind;

// Bounds of a repeat that built: well inside int (repeat_block.cpp checks them).
std::optional<int> bound(const Value& v) {
  if (v.kind != ValueKind::number || !v.is_integer) return std::nullopt;
  return int(v.number);
}

Value string_value(std::string text, FileLoc loc) {
  Value v;
  v.kind = ValueKind::string;
  v.text = std::move(text);
  v.loc = loc;
  return v;
}

class Expander {
 public:
  Expander(const ast::Document& doc, const LoadOptions& options, SourceManager& sources)
      : m_doc(doc),
        m_sources(sources),
        m_params(doc, options, sources, m_scratch),
        m_main_dir(fs::path(sources.name(doc.file)).parent_path()) {}

  ast::Document run() {
    ast::Document out;
    out.file = m_doc.file;
    out.version = m_doc.version;
    out.root.open_loc = m_doc.root.open_loc;
    body(m_doc.root.entries, out.root.entries, "");
    resolve_references(out.root.entries);
    return out;
  }

 private:
  // Entries of the top level or of a repeat body, written out in order into `out`.
  void body(const std::vector<Entry>& in, std::vector<Entry>& out, const std::string& scope) {
    for (const Entry& e : in) {
      if (e.key == "param") {
        m_params.define(e);
      } else if (e.key == "sweep") {
        // Left out with the params it names: the expanded scene is the one image at these
        // values (format/SPEC.md §19).
      } else if (e.key == "repeat") {
        repeat(e, out, scope);
      } else {
        out.push_back(definition(e, scope));
        m_scopes.push_back(scope);
      }
    }
  }

  // As build_repeat: the body once per value, $NAME bound to it, names scoped `[i]`.
  void repeat(const Entry& e, std::vector<Entry>& out, const std::string& scope) {
    if (e.values.size() != 3 || !e.block) return;
    Value from_v = e.values[1], to_v = e.values[2];
    if (!m_params.substitute(from_v) || !m_params.substitute(to_v)) return;
    const std::optional<int> from = bound(from_v), to = bound(to_v);
    if (!from || !to) return;
    const std::string& name = e.values[0].text;
    for (int i = *from; i <= *to; ++i) {
      Value value;
      value.kind = ValueKind::number;
      value.number = double(i);
      value.is_integer = true;
      value.text = fmt::format("{}", i);
      value.loc = e.values[0].loc;
      m_params.bind(name, value, value.loc);
      body(e.block->entries, out, fmt::format("{}[{}]", scope, i));
      m_params.unbind(name);
    }
  }

  // A copy of `e` with its values resolved; a light, material or object defined in a
  // repetition gets its scoped name.
  Entry definition(const Entry& e, const std::string& scope) {
    Entry out = resolved(e);
    const bool named =
        (e.key == "light" || e.key == "object" || (e.key == "material" && !out.values.empty())) &&
        !out.values.empty() &&
        (out.values[0].kind == ValueKind::identifier || out.values[0].kind == ValueKind::string);
    if (named) {
      const std::string full = out.values[0].text + scope;
      if (!scope.empty()) out.values[0] = string_value(full, out.values[0].loc);
      if (e.key == "light") m_lights.insert(full);
      if (e.key == "material") m_materials.insert(full);
    }
    return out;
  }

  Entry resolved(const Entry& e) {
    Entry out;
    out.key = e.key;
    out.loc = e.loc;
    out.last_loc = e.last_loc;
    out.malformed = e.malformed;
    out.values = e.values;
    for (Value& v : out.values) {
      Value copy = v;
      if (m_params.substitute(copy)) v = std::move(copy);
    }
    // `gltf NAME "PATH"`, and a heightfield's `image "PATH"` (the top-level `image` is a
    // block without values).
    if ((e.key == "gltf" && out.values.size() == 2) ||
        (e.key == "image" && out.values.size() == 1)) {
      rebase_path(out.values.back());
    }
    if (e.block) {
      out.block = std::make_unique<ast::Block>();
      out.block->open_loc = e.block->open_loc;
      out.block->close_loc = e.block->close_loc;
      for (const Entry& child : e.block->entries) out.block->entries.push_back(resolved(child));
    }
    return out;
  }

  // A relative path spelled in an included file, made relative to the main file's folder.
  void rebase_path(Value& v) {
    if (v.kind != ValueKind::string || !v.loc.valid() || v.loc.file == m_doc.file) return;
    const fs::path written(v.text);
    if (written.is_absolute()) return;
    const fs::path full =
        (fs::path(m_sources.name(v.loc.file)).parent_path() / written).lexically_normal();
    v.text =
        full.lexically_relative(m_main_dir.empty() ? fs::path(".") : m_main_dir).generic_string();
  }

  // A name used in a repetition means that repetition's own definition first, as the
  // builder resolves it (scoped_candidates): written out, the reference names it in full.
  void resolve_references(std::vector<Entry>& entries) {
    for (size_t i = 0; i < entries.size(); ++i) {
      Entry& e = entries[i];
      if (e.key != "object" || !e.block || m_scopes[i].empty()) continue;
      for (Entry& child : e.block->entries) {
        if (child.key == "material" && !child.block && child.values.size() == 1) {
          resolve(child.values[0], m_materials, m_scopes[i]);
        } else if (child.key == "lights" && child.values.size() == 1) {
          for (Value& name : child.values[0].elements) resolve(name, m_lights, m_scopes[i]);
        }
      }
    }
  }

  static void resolve(Value& v, const std::set<std::string>& defined, const std::string& scope) {
    if (v.kind != ValueKind::identifier && v.kind != ValueKind::string) return;
    for (const std::string& n : scoped_candidates(v.text, scope)) {
      if (defined.count(n)) {
        if (n != v.text) v = string_value(n, v.loc);
        return;
      }
    }
  }

  const ast::Document& m_doc;
  SourceManager& m_sources;
  Diagnostics m_scratch;  // the document built without errors: nothing new is reported
  Params m_params;
  fs::path m_main_dir;
  std::vector<std::string> m_scopes;  // the repetition each top-level entry of the output came from
  std::set<std::string> m_lights, m_materials;
};

}  // namespace

ast::Document expand(const ast::Document& doc, const LoadOptions& options, SourceManager& sources) {
  return Expander(doc, options, sources).run();
}

std::optional<std::string> expand_scene(const std::string& path, const LoadOptions& options,
                                        SourceManager& sources, Diagnostics& diags) {
  if (is_gltf_path(path)) {
    diags.error(
        kNoLoc, fmt::format("\"{}\" is a glTF file, not a glint scene", path),
        "glint expand writes out .glint scenes; place a model with `gltf NAME \"PATH\" { }`");
    return std::nullopt;
  }
  std::optional<ast::Document> doc = parse_scene(path, options, sources, diags);
  if (!doc) return std::nullopt;
  if (!build(*doc, options, sources, diags)) return std::nullopt;
  return parse::write_document(expand(*doc, options, sources));
}

}  // namespace glint::scene
