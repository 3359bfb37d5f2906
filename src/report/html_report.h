// report.html of `dynav paper` and `dynav sweep`: one self-contained page
// (styles and images inside it, no network) built from the markdown that
// dynav writes anyway, so any table a command adds appears on the page.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace dynav {

// Returns the bytes of an image named (relative) in the markdown; throws
// when it cannot.
using ImageReader = std::function<std::string(const std::string& path)>;

struct HtmlLink {
  std::string text;
  std::string href;  // relative to the page
};

struct HtmlReport {
  std::string title;
  std::string markdown;         // the body
  std::vector<HtmlLink> files;  // "Files" at the end: the CSVs beside the page
};

// The page. The markdown subset dynav writes: # headings, paragraphs, "- "
// lists, pipe tables (the second row the |---| rule), `code`, **bold**,
// [text](href) links and ![alt](path) images; images (.png, .svg, .gif) are
// embedded as data: URIs read through read_image. HTML in the text is
// escaped. A short script marks the body data-images="loaded of total"
// once the page has loaded (the browser test reads it).
std::string FormatHtmlReport(const HtmlReport& report, const ImageReader& read_image);

// report.html of `dynav paper`: index.md (whatever tables and planners it
// holds, with the Figs. 4-7 figures embedded) and links to each world
// folder's runs.csv, summary.md and table.md.
std::string FormatPaperHtmlReport(const std::string& index_markdown, const std::vector<std::string>& world_folders,
                                  const ImageReader& read_image);

// RFC 4648 base64 of bytes.
std::string Base64(const std::string& bytes);

}  // namespace dynav
