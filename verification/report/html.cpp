// The HTML page of a suite: the same content as the Markdown page, with a small style sheet and
// the verdict rows coloured by result. Text is escaped; a small subset of inline Markdown in notes,
// reasons and captions is rendered.
#include "verification/report/report_parts.hpp"

#include <fmt/format.h>

#include <sstream>
#include <string_view>

namespace slamsph::verification::report_parts {
namespace {

std::string html_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      case '\r': break;
      default: out += c;
    }
  }
  return out;
}

// Plain text for a table cell or heading: escaped, newlines as <br>.
std::string html_text(std::string_view s) {
  std::string out;
  std::size_t start = 0;
  while (true) {
    const std::size_t nl = s.find('\n', start);
    out += html_escape(s.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start));
    if (nl == std::string_view::npos) break;
    out += "<br>";
    start = nl + 1;
  }
  return out;
}

bool safe_link(std::string_view url) {
  if (url.empty() || url.find_first_of(" \t\n\"'<>") != std::string_view::npos) return false;
  for (std::string_view scheme : {"http://", "https://", "mailto:"})
    if (url.substr(0, scheme.size()) == scheme) return true;
  // Relative links only: no scheme at all.
  const std::size_t colon = url.find(':');
  return colon == std::string_view::npos || url.find_first_of("/?#") < colon;
}

// A small subset of inline Markdown, everything else escaped: `code`, **bold**, [text](url) and
// backslash escapes of punctuation. Raw HTML in the text is shown, not interpreted.
std::string html_inline(std::string_view s) {
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\\' && i + 1 < s.size() && std::string_view("\\`*_[]()#|<>!-.{}+").find(s[i + 1]) != std::string_view::npos) {
      out += html_escape(s.substr(i + 1, 1));
      i += 2;
      continue;
    }
    if (c == '`') {
      const std::size_t end = s.find('`', i + 1);
      if (end != std::string_view::npos) {
        out += "<code>" + html_escape(s.substr(i + 1, end - i - 1)) + "</code>";
        i = end + 1;
        continue;
      }
    }
    if (c == '*' && s.substr(i, 2) == "**") {
      const std::size_t end = s.find("**", i + 2);
      if (end != std::string_view::npos && end > i + 2) {
        out += "<strong>" + html_inline(s.substr(i + 2, end - i - 2)) + "</strong>";
        i = end + 2;
        continue;
      }
    }
    if (c == '[') {
      const std::size_t close = s.find("](", i + 1);
      if (close != std::string_view::npos) {
        const std::size_t end = s.find(')', close + 2);
        const std::string_view text = s.substr(i + 1, close - i - 1);
        if (end != std::string_view::npos && text.find('\n') == std::string_view::npos) {
          const std::string_view url = s.substr(close + 2, end - close - 2);
          if (safe_link(url)) {
            out += "<a href=\"" + html_escape(url) + "\">" + html_inline(text) + "</a>";
            i = end + 1;
            continue;
          }
        }
      }
    }
    out += html_escape(s.substr(i, 1));
    ++i;
  }
  return out;
}

// Markdown paragraphs (separated by blank lines) as <p> elements.
std::string html_paragraphs(const std::string& text, const char* css_class = nullptr) {
  std::string out;
  std::string paragraph;
  const auto flush = [&] {
    const std::string p = trim_trailing(paragraph);
    if (!p.empty()) {
      out += css_class ? fmt::format("<p class=\"{}\">", css_class) : std::string("<p>");
      out += html_inline(p) + "</p>\n";
    }
    paragraph.clear();
  };
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) flush();
    else paragraph += line + "\n";
  }
  flush();
  return out;
}

constexpr const char* kCss = R"(body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif;
  max-width: 62em; margin: 2em auto; padding: 0 1em; line-height: 1.45; color: #222; }
h1 { border-bottom: 2px solid #ddd; padding-bottom: .2em; }
h2 { border-bottom: 1px solid #eee; padding-bottom: .15em; margin-top: 1.6em; }
.meta { color: #555; }
code { background: #f3f3f3; padding: 0 .25em; border-radius: 3px; }
table { border-collapse: collapse; margin: .8em 0; }
th, td { border: 1px solid #ccc; padding: .3em .6em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.pass { background: #f0f9f1; }
tr.fail { background: #fdecea; }
tr.pass td.result { color: #1a7f37; font-weight: bold; }
tr.fail td.result { color: #c62828; font-weight: bold; }
p.summary { font-weight: bold; color: #1a7f37; }
p.summary.fail { color: #c62828; }
figure { margin: 1.2em 0 2em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { color: #444; font-size: .95em; margin-top: .3em; }
)";

std::string html_head(const SuiteResults& r) {
  const std::string title = r.title.empty() ? r.suite : r.title;
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<title>" + html_escape(one_line(title)) + "</title>\n";
  h += "<style>\n" + std::string(kCss) + "</style>\n</head>\n<body>\n";
  h += "<h1>" + html_escape(one_line(title)) + "</h1>\n";
  h += "<p class=\"meta\">Code version: <code>" +
       html_escape(r.code_version.empty() ? std::string("unknown") : one_line(r.code_version)) +
       "</code>; wall time: " + html_escape(wall_time(r.wall_seconds)) + ".</p>\n";
  for (const auto& note : r.notes) h += html_paragraphs(note);
  return h;
}

std::string html_verdicts(const std::vector<Verdict>& verdicts) {
  std::string h;
  h += "<h2>Verdicts</h2>\n";
  h += "<table class=\"verdicts\">\n<thead><tr><th>case</th><th>metric</th><th>value</th>"
       "<th>tolerance</th><th>reason</th><th>result</th></tr></thead>\n<tbody>\n";
  for (const Verdict& v : verdicts) {
    h += v.passed ? "<tr class=\"pass\">" : "<tr class=\"fail\">";
    h += "<td>" + html_text(v.case_name) + "</td>";
    h += "<td>" + html_text(v.metric) + "</td>";
    h += "<td class=\"num\">" + html_escape(format_significant(v.value)) + "</td>";
    h += "<td>" + html_text(describe_tolerance(v)) + "</td>";
    h += "<td>" + html_inline(v.reason) + "</td>";
    h += "<td class=\"result\" title=\"" + html_escape(one_line(v.detail)) + "\">" +
         (v.passed ? "pass" : "FAIL") + "</td>";
    h += "</tr>\n";
  }
  h += "</tbody>\n</table>\n";
  h += fmt::format("<p class=\"summary{}\">{}</p>\n", all_passed(verdicts) ? "" : " fail",
                   summary_line(verdicts));
  return h;
}

std::string html_figures(const SuiteResults& r, const std::vector<PreparedFigure>& prepared) {
  if (r.figures.empty()) return {};
  std::string h = "<h2>Figures</h2>\n";
  for (std::size_t i = 0; i < r.figures.size(); ++i) {
    const Figure& f = r.figures[i];
    h += "<figure>\n";
    h += "<h3>" + html_escape(one_line(f.title.empty() ? f.name : f.title)) + "</h3>\n";
    h += "<img src=\"" + html_escape(image_file(r.suite, f)) + "\" alt=\"" +
         html_escape(one_line(f.caption)) + "\">\n";
    const std::string caption = full_caption(f, prepared[i]);
    if (!caption.empty()) h += "<figcaption>" + html_inline(caption) + "</figcaption>\n";
    h += "</figure>\n";
  }
  return h;
}

std::string html_table(const Table& t) {
  std::string h;
  if (!t.title.empty()) h += "<h3>" + html_escape(one_line(t.title)) + "</h3>\n";
  const std::size_t n = table_columns(t);
  if (n == 0) return h + "<p><em>(empty table)</em></p>\n";
  h += "<table>\n";
  if (!t.header.empty()) {
    h += "<thead><tr>";
    for (std::size_t k = 0; k < n; ++k)
      h += "<th>" + (k < t.header.size() ? html_text(t.header[k]) : std::string()) + "</th>";
    h += "</tr></thead>\n";
  }
  h += "<tbody>\n";
  for (const auto& row : t.rows) {
    h += "<tr>";
    for (std::size_t k = 0; k < n; ++k)
      h += "<td>" + (k < row.size() ? html_text(row[k]) : std::string()) + "</td>";
    h += "</tr>\n";
  }
  h += "</tbody>\n</table>\n";
  return h;
}

}  // namespace

std::string html(const SuiteResults& r, const std::vector<PreparedFigure>& prepared) {
  std::string h = html_head(r) + html_verdicts(r.verdicts) + html_figures(r, prepared);
  if (!r.tables.empty()) {
    h += "<h2>Tables</h2>\n";
    for (const Table& t : r.tables) h += html_table(t);
  }
  h += "</body>\n</html>\n";
  return h;
}

}  // namespace slamsph::verification::report_parts
