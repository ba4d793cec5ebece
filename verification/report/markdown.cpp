// The Markdown page of a suite: heading, notes, the verdict table, figures with captions, tables.
#include "verification/report/report_parts.hpp"

#include <fmt/format.h>

namespace slamsph::verification::report_parts {
namespace {

std::string md_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += "<br>";
    else if (c != '\r') out += c;
  }
  return out;
}

std::string md_alt(const std::string& text) {
  std::string out;
  for (char c : one_line(text)) {
    if (c == '[' || c == ']' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string markdown(const SuiteResults& r, const std::vector<PreparedFigure>& prepared) {
  std::string md;
  md += "# " + one_line(r.title.empty() ? r.suite : r.title) + "\n\n";
  md += fmt::format("Code version: {}; wall time: {}.\n\n",
                    r.code_version.empty() ? std::string("unknown") : one_line(r.code_version),
                    wall_time(r.wall_seconds));
  for (const auto& note : r.notes) {
    const std::string text = trim_trailing(note);
    if (!text.empty()) md += text + "\n\n";
  }

  md += "## Verdicts\n\n";
  md += render_markdown_table(r.verdicts);
  md += "\n" + summary_line(r.verdicts) + "\n\n";

  if (!r.figures.empty()) {
    md += "## Figures\n\n";
    for (std::size_t i = 0; i < r.figures.size(); ++i) {
      const Figure& f = r.figures[i];
      md += "### " + one_line(f.title.empty() ? f.name : f.title) + "\n\n";
      md += "![" + md_alt(f.caption) + "](" + image_file(r.suite, f) + ")\n\n";
      const std::string caption = full_caption(f, prepared[i]);
      if (!caption.empty()) md += caption + "\n\n";
    }
  }

  if (!r.tables.empty()) {
    md += "## Tables\n\n";
    for (const Table& t : r.tables) {
      if (!t.title.empty()) md += "### " + one_line(t.title) + "\n\n";
      const std::size_t n = table_columns(t);
      if (n == 0) {
        md += "*(empty table)*\n\n";
        continue;
      }
      const auto row_text = [n](const std::vector<std::string>& cells) {
        std::string line = "|";
        for (std::size_t k = 0; k < n; ++k)
          line += " " + (k < cells.size() ? md_cell(cells[k]) : std::string()) + " |";
        return line + "\n";
      };
      md += row_text(t.header);
      md += "|";
      for (std::size_t k = 0; k < n; ++k) md += "---|";
      md += "\n";
      for (const auto& row : t.rows) md += row_text(row);
      md += "\n";
    }
  }
  return trim_trailing(md) + "\n";
}

}  // namespace slamsph::verification::report_parts
