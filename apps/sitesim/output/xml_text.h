#pragma once
// Text for XML/HTML/SVG content and attribute values: the five special
// characters become entities, and control characters that XML 1.0 forbids are
// dropped. One function for every writer (SVG, HTML report, JUnit).

#include <string>

namespace sitesim::cli {

inline std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else if (c == '\'')
      out += "&#39;";
    else if (c < 0x20 && c != '\n' && c != '\t' && c != '\r')
      continue;
    else
      out += ch;
  }
  return out;
}

}  // namespace sitesim::cli
