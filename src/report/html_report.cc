#include "report/html_report.h"

#include <sstream>

namespace dynav {
namespace {

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string MimeType(const std::string& path) {
  const auto ends = [&](const char* tail) {
    const std::string t(tail);
    return path.size() >= t.size() && path.compare(path.size() - t.size(), t.size(), t) == 0;
  };
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".gif")) return "image/gif";
  return "image/png";
}

// Inline markup of one line: images, links, `code`, **bold**.
class Inline {
 public:
  explicit Inline(const ImageReader& read_image) : read_image_(read_image) {}

  std::string operator()(const std::string& text) const {
    std::string out;
    for (size_t i = 0; i < text.size();) {
      if (text.compare(i, 2, "![") == 0 || text[i] == '[') {
        const bool image = text[i] == '!';
        const size_t label_start = i + (image ? 2 : 1);
        const size_t label_end = text.find("](", label_start);
        const size_t href_end = label_end == std::string::npos ? label_end : text.find(')', label_end + 2);
        if (href_end != std::string::npos) {
          const std::string label = text.substr(label_start, label_end - label_start);
          const std::string href = text.substr(label_end + 2, href_end - label_end - 2);
          out += image ? Image(label, href) : "<a href=\"" + Escape(href) + "\">" + (*this)(label) + "</a>";
          i = href_end + 1;
          continue;
        }
      }
      if (text[i] == '`') {
        const size_t end = text.find('`', i + 1);
        if (end != std::string::npos) {
          out += "<code>" + Escape(text.substr(i + 1, end - i - 1)) + "</code>";
          i = end + 1;
          continue;
        }
      }
      if (text.compare(i, 2, "**") == 0) {
        const size_t end = text.find("**", i + 2);
        if (end != std::string::npos) {
          out += "<strong>" + (*this)(text.substr(i + 2, end - i - 2)) + "</strong>";
          i = end + 2;
          continue;
        }
      }
      out += Escape(std::string(1, text[i]));
      ++i;
    }
    return out;
  }

 private:
  std::string Image(const std::string& alt, const std::string& path) const {
    return "<figure><img alt=\"" + Escape(alt) + "\" src=\"data:" + MimeType(path) + ";base64," +
           Base64(read_image_(path)) + "\"><figcaption>" + Escape(alt) + "</figcaption></figure>";
  }

  const ImageReader& read_image_;
};

bool IsRule(const std::string& row) { return row.find_first_not_of("|-: ") == std::string::npos; }

std::vector<std::string> Cells(const std::string& row) {
  std::vector<std::string> cells;
  std::string inner = row.substr(1, row.size() - (row.back() == '|' ? 2 : 1));
  std::string cell;
  for (size_t i = 0; i <= inner.size(); ++i) {
    if (i == inner.size() || inner[i] == '|') {
      const size_t a = cell.find_first_not_of(' ');
      const size_t b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
      cell.clear();
    } else {
      cell += inner[i];
    }
  }
  return cells;
}

std::string Table(const std::vector<std::string>& rows, const Inline& inline_html) {
  std::string html = "<table>\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    if (r == 1 && IsRule(rows[r])) continue;
    const char* tag = r == 0 ? "th" : "td";
    html += "<tr>";
    for (const std::string& cell : Cells(rows[r]))
      html += std::string("<") + tag + ">" + inline_html(cell) + "</" + tag + ">";
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string Body(const std::string& markdown, const Inline& inline_html) {
  std::vector<std::string> lines;
  std::istringstream in(markdown);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string html;
  for (size_t i = 0; i < lines.size();) {
    const std::string& line = lines[i];
    if (line.find_first_not_of(' ') == std::string::npos) {
      ++i;
    } else if (line[0] == '#') {
      const size_t level = std::min<size_t>(line.find_first_not_of('#'), 4);
      const std::string text = line.substr(line.find_first_not_of("# "));
      const std::string tag = "h" + std::to_string(level);
      html += "<" + tag + ">" + inline_html(text) + "</" + tag + ">\n";
      ++i;
    } else if (line[0] == '|') {
      std::vector<std::string> rows;
      for (; i < lines.size() && !lines[i].empty() && lines[i][0] == '|'; ++i) rows.push_back(lines[i]);
      html += Table(rows, inline_html);
    } else if (line.rfind("- ", 0) == 0) {
      html += "<ul>\n";
      for (; i < lines.size() && lines[i].rfind("- ", 0) == 0; ++i)
        html += "<li>" + inline_html(lines[i].substr(2)) + "</li>\n";
      html += "</ul>\n";
    } else if (line.rfind("    ", 0) == 0) {
      html += "<pre>";
      for (; i < lines.size() && lines[i].rfind("    ", 0) == 0; ++i) html += Escape(lines[i].substr(4)) + "\n";
      html += "</pre>\n";
    } else {
      std::string paragraph;
      for (; i < lines.size() && !lines[i].empty() && lines[i][0] != '#' && lines[i][0] != '|' &&
             lines[i].rfind("- ", 0) != 0;
           ++i)
        paragraph += (paragraph.empty() ? "" : " ") + lines[i];
      html += "<p>" + inline_html(paragraph) + "</p>\n";
    }
  }
  return html;
}

constexpr char kStyle[] =
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}"
    "table{border-collapse:collapse;margin:1em 0;font-size:0.9em}"
    "th,td{border:1px solid #bbb;padding:0.25em 0.6em;text-align:right}"
    "th{background:#eee}td:first-child,th:first-child{text-align:left}"
    "figure{display:inline-block;margin:0.5em}figure img{max-width:100%;border:1px solid #ddd}"
    "figcaption{font-size:0.85em;color:#555}code{background:#f4f4f4;padding:0 0.2em}"
    "h1{border-bottom:2px solid #444}h2{border-bottom:1px solid #bbb;margin-top:1.6em}";

// Counts the images that decoded, for the browser test and for a reader who
// wonders why a figure is blank.
constexpr char kImageCheck[] =
    "window.addEventListener('load',function(){var im=document.images,ok=0;"
    "for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)ok++;}"
    "document.body.setAttribute('data-images',ok+' of '+im.length);});";

}  // namespace

std::string FormatHtmlReport(const HtmlReport& report, const ImageReader& read_image) {
  const Inline inline_html(read_image);
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     Escape(report.title) + "</title>\n<style>" + kStyle + "</style>\n<script>" + kImageCheck +
                     "</script>\n</head>\n<body>\n";
  html += Body(report.markdown, inline_html);
  if (!report.files.empty()) {
    html += "<h2>Files</h2>\n<ul>\n";
    for (const HtmlLink& link : report.files)
      html += "<li><a href=\"" + Escape(link.href) + "\">" + Escape(link.text) + "</a></li>\n";
    html += "</ul>\n";
  }
  return html + "</body>\n</html>\n";
}

}  // namespace dynav

namespace dynav {

std::string FormatPaperHtmlReport(const std::string& index_markdown, const std::vector<std::string>& world_folders,
                                  const ImageReader& read_image) {
  HtmlReport report;
  report.title = "dynav paper: Tables I-IV and Figs. 4-7";
  report.markdown = index_markdown;
  report.files = {{"summary.json (every number of this page)", "summary.json"}, {"index.md", "index.md"}};
  for (const std::string& world : world_folders)
    for (const char* file : {"runs.csv", "summary.md", "table.md"})
      report.files.push_back({world + "/" + file, world + "/" + file});
  return FormatHtmlReport(report, read_image);
}

}  // namespace dynav
