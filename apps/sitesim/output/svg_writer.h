#pragma once
// The one SVG writer of every picture sitesim draws (the roadmap of
// `sitesim roadmap`, the (s, t) diagram of `sitesim plan`, the sweep's
// trade-off chart): elements with their attributes in the order given, text
// content escaped by xml_escape, numbers in the picture's own number form
// (docs/cli.md, "Numbers": pictures get fixed decimals or a few significant
// digits). Header-only, as xml_text.h, so every target that draws compiles it.

#include "xml_text.h"

#include <array>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace sitesim::cli {

class SvgWriter {
 public:
  using NumberForm = std::string (*)(double);

  /// One attribute; the value is written as given (constants, or numbers made by num()).
  struct Attr {
    std::string_view name;
    std::string value;
  };
  using Attrs = std::vector<Attr>;

  /// `number` formats every number of the picture (attributes, points, tick labels).
  explicit SvgWriter(NumberForm form = stream_number) : number_(form) {}

  /// A double as std::ostream writes it by default (%g, 6 significant digits).
  static std::string stream_number(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  }

  std::string number(double v) const { return number_(v); }
  Attr num(std::string_view name, double v) const { return {name, number_(v)}; }

  /// "x,y x,y ... " (each pair followed by a space): the points of a polygon or polyline.
  std::string points(const std::vector<std::array<double, 2>>& pts) const {
    std::string s;
    for (const auto& p : pts) s += number_(p[0]) + "," + number_(p[1]) + " ";
    return s;
  }

  /// <tag attrs> followed by `end` (a newline unless the next element shares the line).
  SvgWriter& open(std::string_view tag, const Attrs& attrs = {}, std::string_view end = "\n") {
    start(tag, attrs);
    out_ += '>';
    out_ += end;
    return *this;
  }
  /// The root element with the SVG namespace first.
  SvgWriter& open_svg(const Attrs& attrs) {
    out_ += "<svg xmlns=\"http://www.w3.org/2000/svg\"";
    append(attrs);
    out_ += ">\n";
    return *this;
  }
  /// </tag> followed by `end`.
  SvgWriter& close(std::string_view tag, std::string_view end = "\n") {
    out_ += "</";
    out_ += tag;
    out_ += '>';
    out_ += end;
    return *this;
  }
  /// An empty element <tag attrs/> followed by `end`.
  SvgWriter& element(std::string_view tag, const Attrs& attrs, std::string_view end = "\n") {
    start(tag, attrs);
    out_ += "/>";
    out_ += end;
    return *this;
  }
  /// <tag attrs>escaped content</tag> followed by `end` (text, title, style).
  SvgWriter& text_element(std::string_view tag, const Attrs& attrs, const std::string& content,
                          std::string_view end = "\n") {
    start(tag, attrs);
    out_ += '>';
    out_ += xml_escape(content);
    return close(tag, end);
  }
  SvgWriter& text(const Attrs& attrs, const std::string& content, std::string_view end = "\n") {
    return text_element("text", attrs, content, end);
  }
  /// A style sheet (CSS: written as it is, it holds no markup).
  SvgWriter& style(std::string_view css) {
    out_ += "<style>";
    out_ += css;
    out_ += "</style>\n";
    return *this;
  }

  const std::string& str() const { return out_; }

 private:
  void start(std::string_view tag, const Attrs& attrs) {
    out_ += '<';
    out_ += tag;
    append(attrs);
  }
  void append(const Attrs& attrs) {
    for (const Attr& a : attrs) {
      out_ += ' ';
      out_ += a.name;
      out_ += "=\"";
      out_ += a.value;
      out_ += '"';
    }
  }

  NumberForm number_;
  std::string out_;
};

}  // namespace sitesim::cli
