#pragma once
// One self-contained HTML page (issue 19): inline CSS and SVG, no script and no network, so that
// a report opens anywhere, prints, and can be filed with a laboratory report as one file.
//
//   report::HtmlPage page("SGC run out/");
//   page.heading("Compaction curve");
//   page.figure(chart.svg(), "%G_mm against gyrations");
//   page.table({"", "N_ini", "N_des"}, {{"height (mm)", "52.1", "48.3"}});
//   std::string html = page.html();

#include <string>
#include <string_view>
#include <vector>

namespace hmadem::report {

// The <meta name="generator"> every page carries, so that a later report may replace it.
inline constexpr std::string_view kGeneratorMeta =
    "<meta name=\"generator\" content=\"hmadem report\">";

// `text` with &, <, > and " replaced by their entities (io::escapeMarkup); the page quotes
// its attributes with ".
std::string escapeHtml(std::string_view text);

class HtmlPage {
 public:
  explicit HtmlPage(std::string title);

  HtmlPage& heading(std::string_view text);     // a section: <h2>
  HtmlPage& subheading(std::string_view text);  // <h3>
  HtmlPage& paragraph(std::string_view text);
  // A remark the reader must not miss (a failed quasi-static check, a missing file): boxed.
  HtmlPage& warning(std::string_view text);
  // A table with a header row; every row is padded or cut to the header's width.
  HtmlPage& table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows);
  // Pairs of name and value, two columns.
  HtmlPage& keyValues(const std::vector<std::pair<std::string, std::string>>& rows);
  // An SVG picture made by this program (its markup is trusted; an XML declaration in front of
  // the <svg> element is dropped) with a caption.
  HtmlPage& figure(std::string_view svg, std::string_view caption);
  // Text shown as it is, in a monospace block (a log, a scenario file).
  HtmlPage& preformatted(std::string_view text);

  // An id no other figure of this page has ("fig1", "fig2", ...), for an SVG's clip path.
  std::string nextFigureId();

  std::string html() const;

 private:
  int figures_ = 0;
  std::string title_;
  std::string body_;
};

}  // namespace hmadem::report
