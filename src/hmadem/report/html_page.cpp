#include "hmadem/report/html_page.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "hmadem/io/svg_plot.hpp"

namespace hmadem::report {
namespace {

// Printable on A4, readable on a screen; figures scale down with the page.
constexpr std::string_view kStyle = R"(
body { font-family: sans-serif; max-width: 1000px; margin: 2em auto; padding: 0 1em; color: #222; }
h1 { font-size: 1.5em; border-bottom: 2px solid #444; padding-bottom: 0.2em; }
h2 { font-size: 1.2em; margin-top: 1.8em; border-bottom: 1px solid #bbb; }
h3 { font-size: 1.05em; }
table { border-collapse: collapse; margin: 0.6em 0; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }
th { background: #f0f0f0; }
td:first-child, th:first-child { text-align: left; }
figure { margin: 1em 0; }
figure svg { max-width: 100%; height: auto; }
figcaption { font-size: 0.9em; color: #555; }
.warning { border: 1px solid #c60; background: #fff4e6; padding: 0.4em 0.8em; }
pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
)";

}  // namespace

std::string escapeHtml(std::string_view text) {
  return io::escapeMarkup(text);
}

HtmlPage::HtmlPage(std::string title) : title_(std::move(title)) {}

HtmlPage& HtmlPage::heading(std::string_view text) {
  body_ += fmt::format("<h2>{}</h2>\n", escapeHtml(text));
  return *this;
}

HtmlPage& HtmlPage::subheading(std::string_view text) {
  body_ += fmt::format("<h3>{}</h3>\n", escapeHtml(text));
  return *this;
}

HtmlPage& HtmlPage::paragraph(std::string_view text) {
  body_ += fmt::format("<p>{}</p>\n", escapeHtml(text));
  return *this;
}

HtmlPage& HtmlPage::warning(std::string_view text) {
  body_ += fmt::format("<p class=\"warning\">{}</p>\n", escapeHtml(text));
  return *this;
}

HtmlPage& HtmlPage::table(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table>\n<tr>";
  for (const auto& h : header) body_ += "<th>" + escapeHtml(h) + "</th>";
  body_ += "</tr>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (std::size_t i = 0; i < header.size(); ++i) {
      body_ += "<td>" + (i < row.size() ? escapeHtml(row[i]) : std::string()) + "</td>";
    }
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
  return *this;
}

HtmlPage& HtmlPage::keyValues(const std::vector<std::pair<std::string, std::string>>& rows) {
  std::vector<std::vector<std::string>> cells;
  cells.reserve(rows.size());
  for (const auto& [key, value] : rows) cells.push_back({key, value});
  return table({"setting", "value"}, cells);
}

HtmlPage& HtmlPage::figure(std::string_view svg, std::string_view caption) {
  const auto start = svg.find("<svg");
  if (start != std::string_view::npos) svg.remove_prefix(start);
  body_ += fmt::format("<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>\n", svg,
                       escapeHtml(caption));
  return *this;
}

HtmlPage& HtmlPage::preformatted(std::string_view text) {
  body_ += fmt::format("<pre>{}</pre>\n", escapeHtml(text));
  return *this;
}

std::string HtmlPage::nextFigureId() {
  return "fig" + std::to_string(++figures_);
}

std::string HtmlPage::html() const {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "{3}\n<title>{0}</title>\n<style>{1}</style>\n</head>\n<body>\n<h1>{0}</h1>\n{2}</body>\n"
      "</html>\n",
      escapeHtml(title_), kStyle, body_, kGeneratorMeta);
}

}  // namespace hmadem::report
