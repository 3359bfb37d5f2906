// report.html: the markdown subset dynav writes, rendered to one page with
// its images inside.
#include "report/html_report.h"

#include <string>

#include <gtest/gtest.h>

namespace dynav {
namespace {

TEST(Base64Test, Rfc4648Vectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(HtmlReportTest, TablesHeadingsListsAndEmbeddedImages) {
  HtmlReport report;
  report.title = "t <1>";
  report.markdown =
      "# Title & more\n\nSome `code` and **bold** text,\nwrapped.\n\n"
      "| a | b |\n|---|---|\n| 1 | <x> |\n\n- [link](runs.csv)\n- second\n\n![fig](plots/p.png)\n";
  report.files = {{"sweep.csv", "sweep.csv"}};
  std::string asked;
  const std::string html = FormatHtmlReport(report, [&](const std::string& path) {
    asked += path + ";";
    return std::string("foobar");
  });
  EXPECT_EQ(asked, "plots/p.png;");
  EXPECT_NE(html.find("<title>t &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<h1>Title &amp; more</h1>"), std::string::npos);
  EXPECT_NE(html.find("<p>Some <code>code</code> and <strong>bold</strong> text, wrapped.</p>"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>a</th><th>b</th></tr>\n<tr><td>1</td><td>&lt;x&gt;</td></tr>"), std::string::npos);
  EXPECT_EQ(html.find("---"), std::string::npos);  // the rule row is no table row
  EXPECT_NE(html.find("<li><a href=\"runs.csv\">link</a></li>"), std::string::npos);
  EXPECT_NE(html.find("<img alt=\"fig\" src=\"data:image/png;base64,Zm9vYmFy\">"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"sweep.csv\">sweep.csv</a>"), std::string::npos);
  // Self-contained: nothing is fetched from elsewhere.
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_EQ(html.find(" src=\"plots"), std::string::npos);
}

TEST(HtmlReportTest, SvgAndGifGetTheirTypes) {
  HtmlReport report;
  report.markdown = "![a](x.svg) ![b](y.gif)\n";
  const std::string html = FormatHtmlReport(report, [](const std::string&) { return std::string("f"); });
  EXPECT_NE(html.find("data:image/svg+xml;base64,Zg=="), std::string::npos);
  EXPECT_NE(html.find("data:image/gif;base64,Zg=="), std::string::npos);
}

}  // namespace
}  // namespace dynav
