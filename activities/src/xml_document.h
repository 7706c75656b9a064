#pragma once
// An XML file read by libxml2 for schedule.import (docs/scenario-format.md,
// section 9.6): parsed under the limits of that section, with the line of
// every element for messages. Private to activities.

#include <libxml/tree.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sitesim::activities::detail {

/// Largest schedule file accepted, in bytes (as site.dxf).
inline constexpr std::size_t kMaxXmlBytes = 64u << 20;
/// Most activities (tasks) one imported schedule may hold.
inline constexpr std::size_t kMaxImportedActivities = 100000;
/// Most precedence links one imported schedule may hold, after summary tasks
/// are expanded to the tasks below them.
inline constexpr std::size_t kMaxImportedLinks = 1000000;

struct XmlDocFree {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using XmlDoc = std::unique_ptr<xmlDoc, XmlDocFree>;

/// Parses the file; nullopt with `error` ("line L, column C: ...", or why the
/// file cannot be read) otherwise. A document type declaration (DTD) is an
/// error: neither format has one, and its entities are the classic way to
/// make a small file expand without bound.
std::optional<XmlDoc> read_xml(const std::string& path, std::string& error);

/// The element's local name (without namespace prefix).
std::string xml_name(const xmlNode* n);
/// The element's 1-based line in the file.
int xml_line(const xmlNode* n);
/// The element children of `n` named `name` (all of them when `name` is null).
std::vector<const xmlNode*> xml_children(const xmlNode* n, const char* name = nullptr);
/// The first element child named `name`, or null.
const xmlNode* xml_child(const xmlNode* n, const char* name);
/// The text of the element, white space trimmed at both ends.
std::string xml_text(const xmlNode* n);
/// The text of child `name`, or nullopt when there is no such child.
std::optional<std::string> xml_child_text(const xmlNode* n, const char* name);

}  // namespace sitesim::activities::detail
