#include "scene/entry_reader.h"

#include <fmt/format.h>

#include "scene/build_context.h"

namespace glint::scene {

namespace {

std::span<const ast::Entry> block_entries(const ast::Entry& block) {
  if (!block.block) return {};
  return block.block->entries;
}

}  // namespace

EntryReader::EntryReader(const ast::Entry& block, BuildContext& cx)
    : EntryReader(block_entries(block), block.key, cx) {}

EntryReader::EntryReader(std::span<const ast::Entry> entries, std::string_view name,
                         BuildContext& cx)
    : m_entries(entries), m_name(name), m_cx(cx), m_used(entries.size(), false) {}

size_t EntryReader::index(const ast::Entry& e) const {
  return size_t(&e - m_entries.data());
}

const ast::Entry* EntryReader::find(std::string_view key) const {
  for (const ast::Entry& e : m_entries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

std::optional<ast::Value> EntryReader::value(const ast::Entry& e, size_t i) {
  use(e);
  return m_cx.header_value(e, i);
}

void EntryReader::use(const ast::Entry& e) {
  m_used[index(e)] = true;
}

void EntryReader::no_effect(const ast::Entry& e, std::string message, std::string hint) {
  use(e);
  m_cx.diags.warning(e.loc, std::move(message), std::move(hint));
}

void EntryReader::finish() {
  for (size_t i = 0; i < m_entries.size(); ++i) {
    if (m_used[i]) continue;
    // The parser's schema and the builders list the same keys; a new key must reach both.
    m_cx.diags.error(m_entries[i].loc, fmt::format("internal: key \"{}\" in {} has no builder",
                                                   m_entries[i].key, m_name));
  }
}

}  // namespace glint::scene
