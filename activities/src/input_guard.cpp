#include "input_guard.h"

namespace sitesim::activities::detail {
namespace {

struct Cursor {
  int line = 1;
  int column = 1;
};

bool check_encoding(const std::string& text, Diagnostics& diags) {
  Cursor at;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    char32_t cp = 0;
    const std::size_t n = utf8_decode(text, i, cp);
    const bool control =
        c != '\n' && c != '\r' && c != '\t' && static_cast<unsigned char>(c) < 0x20;
    // Invalid UTF-8 (overlong, surrogate, out of range, truncated) or a control character.
    if (n == 0 || control) {
      diags.error_at({at.line, at.column}, "",
                     "the file is not a YAML text file (binary or non-UTF-8 data here)");
      return false;
    }
    if (c == '\n') {
      ++at.line;
      at.column = 1;
    } else {
      ++at.column;
    }
    i += n;
  }
  return true;
}

// Upper bound on the nesting depth: flow brackets outside quotes and comments,
// plus block nesting (each level is indented further, or is one more compact
// "- " indicator on the same line).
bool check_nesting(const std::string& text, Diagnostics& diags) {
  int flow = 0;
  Cursor at;
  bool line_start = true;
  int indent = 0;
  char quote = 0;
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++at.line;
      at.column = 1;
      line_start = true;
      indent = 0;
      comment = false;
      continue;
    }
    ++at.column;
    if (comment) continue;
    if (quote) {
      if (quote == '"' && c == '\\' && i + 1 < text.size() && text[i + 1] != '\n')
        ++i;  // escaped character
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (line_start && (c == ' ' || (c == '-' && i + 1 < text.size() && text[i + 1] == ' '))) {
      ++indent;
    } else {
      line_start = false;
    }
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n'))
      comment = true;
    else if (c == '"' || c == '\'')
      quote = (i == 0 || text[i - 1] == ' ' || text[i - 1] == '[' || text[i - 1] == ',' ||
               text[i - 1] == '{' || text[i - 1] == ':')
                  ? c
                  : 0;
    else if (c == '[' || c == '{')
      ++flow;
    else if ((c == ']' || c == '}') && flow > 0)
      --flow;
    if (flow + indent / 2 > kMaxNesting) {
      diags.error_at(
          {at.line, at.column - 1}, "",
          "the document is nested more than " + std::to_string(kMaxNesting) + " levels deep");
      return false;
    }
  }
  return true;
}

}  // namespace

std::size_t utf8_decode(const std::string& s, std::size_t i, char32_t& cp) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned c = byte(i);
  if (c < 0x80) {
    cp = c;
    return 1;
  }
  // Lead byte: sequence length, payload bits, smallest code point of that length.
  const std::size_t n = (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  char32_t v = c & (n == 2 ? 0x1Fu : n == 3 ? 0x0Fu : 0x07u);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) >> 6) != 0x2) return 0;
    v = (v << 6) | (byte(i + k) & 0x3Fu);
  }
  constexpr char32_t kMin[] = {0, 0, 0x80, 0x800, 0x10000};
  if (v < kMin[n] || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF)) return 0;
  cp = v;
  return n;
}

bool valid_utf8(const std::string& s) {
  char32_t cp = 0;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_decode(s, i, cp);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

bool check_scenario_text(const std::string& text, Diagnostics& diags) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    diags.error_at({}, "",
                   "the file is empty (expected a scenario map starting with 'sitesim: 1')");
    return false;
  }
  return check_encoding(text, diags) && check_nesting(text, diags);
}

}  // namespace sitesim::activities::detail
