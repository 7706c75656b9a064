// Plain text of DXF TEXT and MTEXT values (the labels that name obstacles and points).
#include "dxf_drawing.h"

#include <cctype>

namespace sitesim::activities::detail {
namespace {

void append_utf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// `\U+XXXX` at i (4 hex digits): appends the character, returns the length read (0 if none).
std::size_t unicode_escape(const std::string& s, std::size_t i, std::string& out) {
  if (s.compare(i, 3, "\\U+") != 0 || i + 7 > s.size()) return 0;
  unsigned long cp = 0;
  for (std::size_t k = i + 3; k < i + 7; ++k) {
    const unsigned char h = static_cast<unsigned char>(s[k]);
    if (!std::isxdigit(h)) return 0;
    cp = cp * 16 +
         static_cast<unsigned long>(std::isdigit(h) ? h - '0' : std::tolower(h) - 'a' + 10);
  }
  if (cp >= 0xD800 && cp <= 0xDFFF) cp = 0xFFFD;  // a lone surrogate is no character
  append_utf8(out, cp);
  return 7;
}

// `%%d`, `%%c`, `%%p`, `%%%`, `%%u`, `%%o`, `%%nnn` at i: returns the length read (0 if none).
std::size_t percent_code(const std::string& s, std::size_t i, std::string& out) {
  if (s.compare(i, 2, "%%") != 0 || i + 2 >= s.size()) return 0;
  const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(s[i + 2])));
  if (c == 'd')
    out += "\u00B0";
  else if (c == 'c')
    out += "\u2300";
  else if (c == 'p')
    out += "\u00B1";
  else if (c == '%')
    out += "%";
  else if (c == 'u' || c == 'o' || c == 'k') {
  } else if (std::isdigit(static_cast<unsigned char>(c)) && i + 4 < s.size() &&
             std::isdigit(static_cast<unsigned char>(s[i + 3])) &&
             std::isdigit(static_cast<unsigned char>(s[i + 4]))) {
    const int code = (s[i + 2] - '0') * 100 + (s[i + 3] - '0') * 10 + (s[i + 4] - '0');
    append_utf8(out, code < 32 ? ' ' : static_cast<unsigned long>(code));
    return 5;
  } else {
    return 0;
  }
  return 3;
}

// An MTEXT backslash code at i (s[i] == '\\'): appends its text, returns the length read.
std::size_t mtext_code(const std::string& s, std::size_t i, std::string& out) {
  if (i + 1 >= s.size()) return 1;
  const char c = s[i + 1];
  switch (c) {
    case 'P':
    case 'X':
    case '~':
      out += ' ';
      return 2;
    case '\\':
    case '{':
    case '}':
      out += c;
      return 2;
    case 'L':
    case 'l':
    case 'O':
    case 'o':
    case 'K':
    case 'k':
      return 2;
    case 'S': {  // stacked fraction \Snum^den; -> num/den
      const std::size_t end = s.find(';', i + 2);
      const std::string body =
          s.substr(i + 2, end == std::string::npos ? std::string::npos : end - i - 2);
      for (char b : body) out += (b == '^' || b == '#') ? '/' : b;
      return end == std::string::npos ? s.size() - i : end - i + 1;
    }
    case 'f':
    case 'F':
    case 'H':
    case 'W':
    case 'Q':
    case 'T':
    case 'C':
    case 'c':
    case 'A':
    case 'p': {
      const std::size_t end = s.find(';', i + 2);  // a parameter up to ';'
      return end == std::string::npos ? s.size() - i : end - i + 1;
    }
    default:
      out += c;
      return 2;
  }
}

std::string squeeze_spaces(const std::string& s) {
  std::string out;
  bool space = false;
  for (char c : s) {
    const bool is_space = c == ' ' || c == '\t' || c == '\r' || c == '\n';
    if (is_space) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

}  // namespace

std::string dxf_plain_text(const std::string& raw, bool mtext) {
  std::string out;
  for (std::size_t i = 0; i < raw.size();) {
    if (std::size_t n = unicode_escape(raw, i, out)) {
      i += n;
      continue;
    }
    if (std::size_t n = percent_code(raw, i, out)) {
      i += n;
      continue;
    }
    if (mtext && raw[i] == '\\') {
      i += mtext_code(raw, i, out);
      continue;
    }
    if (mtext && (raw[i] == '{' || raw[i] == '}')) {
      ++i;
      continue;
    }
    if (raw[i] == '^' && i + 1 < raw.size() && raw[i + 1] != ' ') {
      out += ' ';
      i += 2;
      continue;
    }  // ^I, ^J: control
    out += raw[i++];
  }
  return squeeze_spaces(out);
}

std::string dxf_layer_key(const std::string& name) {
  std::string out = name;
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace sitesim::activities::detail
