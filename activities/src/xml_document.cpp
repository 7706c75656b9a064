#include "xml_document.h"

#include "input_file.h"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>

namespace sitesim::activities::detail {
namespace {

std::string trim(std::string s) {
  const char* ws = " \t\r\n";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

// The line of byte `offset` of `text`.
int line_of(const std::string& text, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

}  // namespace

std::optional<XmlDoc> read_xml(const std::string& path, std::string& error) {
  std::ifstream in;
  if (!open_input_file(path, kMaxXmlBytes, in, error)) return std::nullopt;
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  if (text.empty()) {
    error = "the file is empty (expected an XML document)";
    return std::nullopt;
  }
  if (text.size() > kMaxXmlBytes) {  // grew since it was measured
    error = "the file is too large (the limit is " + std::to_string(kMaxXmlBytes >> 20) + " MiB)";
    return std::nullopt;
  }
  // A DOCTYPE is refused before libxml2 reads its entity declarations.
  if (const auto at = text.find("<!DOCTYPE"); at != std::string::npos) {
    error = "line " + std::to_string(line_of(text, at)) +
            ": a document type declaration (<!DOCTYPE ...>) is not accepted (schedule exports have "
            "none)";
    return std::nullopt;
  }
  static std::once_flag init;
  std::call_once(init, [] { xmlInitParser(); });
  std::unique_ptr<xmlParserCtxt, void (*)(xmlParserCtxt*)> ctxt(xmlNewParserCtxt(),
                                                                xmlFreeParserCtxt);
  if (!ctxt) {
    error = "the XML parser could not start (out of memory)";
    return std::nullopt;
  }
  // Without XML_PARSE_HUGE libxml2 keeps its own limits: 256 levels of
  // nesting, 10 MB per text node. No network, no entity substitution.
  const int options = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING |
                      XML_PARSE_BIG_LINES | XML_PARSE_NOCDATA;
  xmlDoc* doc = xmlCtxtReadMemory(ctxt.get(), text.data(), static_cast<int>(text.size()),
                                  path.c_str(), nullptr, options);
  if (!doc || !ctxt->wellFormed) {
    if (doc) xmlFreeDoc(doc);
    const xmlError* e = xmlCtxtGetLastError(ctxt.get());
    std::string msg = e && e->message ? trim(e->message) : std::string("not well-formed XML");
    if (msg.find("Excessive depth") != std::string::npos)
      msg = "elements nested more than 256 levels deep";
    error = "malformed XML";
    if (e && e->line > 0) {
      error = "line " + std::to_string(e->line);
      if (e->int2 > 0) error += ", column " + std::to_string(e->int2);
      error += ": malformed XML";
    }
    error += ": " + msg;
    return std::nullopt;
  }
  if (doc->intSubset || doc->extSubset) {  // a DOCTYPE the scan above missed (another encoding)
    xmlFreeDoc(doc);
    error =
        "a document type declaration (<!DOCTYPE ...>) is not accepted (schedule exports have none)";
    return std::nullopt;
  }
  if (!xmlDocGetRootElement(doc)) {
    xmlFreeDoc(doc);
    error = "the document has no root element";
    return std::nullopt;
  }
  return XmlDoc(doc);
}

std::string xml_name(const xmlNode* n) {
  return n && n->name ? reinterpret_cast<const char*>(n->name) : "";
}

int xml_line(const xmlNode* n) {
  const long l = xmlGetLineNo(n);
  return l > 0 && l < 2147483647L ? static_cast<int>(l) : 0;
}

std::vector<const xmlNode*> xml_children(const xmlNode* n, const char* name) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = n ? n->children : nullptr; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    if (!name || std::strcmp(reinterpret_cast<const char*>(c->name), name) == 0) out.push_back(c);
  }
  return out;
}

const xmlNode* xml_child(const xmlNode* n, const char* name) {
  for (const xmlNode* c = n ? n->children : nullptr; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE &&
        std::strcmp(reinterpret_cast<const char*>(c->name), name) == 0)
      return c;
  return nullptr;
}

std::string xml_text(const xmlNode* n) {
  xmlChar* s = xmlNodeGetContent(n);
  if (!s) return {};
  std::string out(reinterpret_cast<const char*>(s));
  xmlFree(s);
  return trim(out);
}

std::optional<std::string> xml_child_text(const xmlNode* n, const char* name) {
  const xmlNode* c = xml_child(n, name);
  if (!c) return std::nullopt;
  return xml_text(c);
}

}  // namespace sitesim::activities::detail
