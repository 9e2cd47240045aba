#include "vprbench/report/html_text.h"

#include <fstream>

#include <gtest/gtest.h>

#include "vprbench/core/error.h"
#include "vprbench/testing/test_support.h"

namespace vprbench::report {
namespace {

TEST(Base64, MatchesRfc4648TestVectors) {
  // RFC 4648 section 10.
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
}

TEST(Base64, EncodesHighBytes) {
  EXPECT_EQ(base64_encode(std::string("\xff\xfe\x00", 3)), "//4A");
  EXPECT_EQ(base64_encode(std::string("\x89PNG", 4)), "iVBORw==");
}

TEST(HtmlEscape, EscapesMarkupAndQuotes) {
  EXPECT_EQ(html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(html_escape("plain — text"), "plain — text");
}

TEST(InlinePngFigure, EmbedsTheFileAndEscapesTheAltText) {
  testing::TempDir dir;
  std::ofstream(dir.path() / "f.png", std::ios::binary) << "foobar";
  EXPECT_EQ(inline_png_figure_html(dir.path() / "f.png", "a<b", "<i>cap</i>"),
            "<figure><img alt=\"a&lt;b\" src=\"data:image/png;base64,Zm9vYmFy\"><figcaption><i>cap</i></figcaption>"
            "</figure>\n");
  try {
    (void)inline_png_figure_html(dir.path() / "absent.png", "", "");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((dir.path() / "absent.png").string()), std::string::npos);
  }
}

}  // namespace
}  // namespace vprbench::report
