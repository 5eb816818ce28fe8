// The one way a block builder reads its entries: in source order, each value with its
// $parameters substituted, each entry marked as used when read. What stays unread at the end
// is a builder bug (the schema accepts a key no builder reads) and is reported as one.
// A key that is valid but has no effect where it stands is a located warning (no_effect).
// Private to scene/.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "glint/parse/ast.h"

namespace glint::scene {

struct BuildContext;

class EntryReader {
 public:
  // The entries of `block`'s `{ ... }` (none when it has none); `name` is for messages.
  EntryReader(const ast::Entry& block, BuildContext& cx);
  EntryReader(std::span<const ast::Entry> entries, std::string_view name, BuildContext& cx);

  std::span<const ast::Entry> entries() const { return m_entries; }
  // The first entry of `key`, or null; does not mark it used.
  const ast::Entry* find(std::string_view key) const;

  // Value `i` of `e` with its $parameters substituted, marking `e` used; nullopt when the
  // parser already reported the entry, or after an error in a substitution.
  std::optional<ast::Value> value(const ast::Entry& e, size_t i = 0);
  // Marks `e` used without reading a value (a block-valued key read by another reader).
  void use(const ast::Entry& e);
  // A warning at `e`'s key: it is valid here but changes nothing. Marks `e` used.
  void no_effect(const ast::Entry& e, std::string message, std::string hint = {});
  // Reports every entry that nothing read.
  void finish();

 private:
  size_t index(const ast::Entry& e) const;

  std::span<const ast::Entry> m_entries;
  std::string m_name;
  BuildContext& m_cx;
  std::vector<bool> m_used;
};

}  // namespace glint::scene
