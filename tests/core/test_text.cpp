#include <catch2/catch.hpp>

#include "core/text.h"

using namespace ib;

TEST_CASE("names copied into output files are well-formed UTF-8", "[core][text]") {
    CHECK(printable_utf8("arm left") == "arm left");
    CHECK(printable_utf8("h\xC3\xA9llo \xE2\x82\xAC") == "h\xC3\xA9llo \xE2\x82\xAC");  // é, €
    const std::string bad = printable_utf8("a\xFF" "b\xC3" "c\xED\xA0\x80" "d\x01");
    CHECK(bad == "a\xEF\xBF\xBD" "b\xEF\xBF\xBD" "c\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD" "d\xEF\xBF\xBD");
    CHECK(printable_utf8("tab\there", false) == "tab\there");
    CHECK(printable_utf8("x\x01y", true) == "x\x01y");
    CHECK(printable_utf8("\xC0\xAF") == "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong '/'
}

TEST_CASE("XML text: markup characters escaped, invalid bytes and controls replaced", "[core][text]") {
    CHECK(xml_escaped("a & b < c > \"d\"") == "a &amp; b &lt; c &gt; &quot;d&quot;");
    CHECK(xml_escaped("x\x01y") == "x\xEF\xBF\xBDy");
    CHECK(xml_escaped("caf\xC3\xA9") == "caf\xC3\xA9");
    // Tabs and line ends as references: an XML parser keeps those exactly
    // (a raw CR in an attribute comes back as LF, or is dropped).
    CHECK(xml_escaped("a\tb\nc\rd") == "a&#9;b&#10;c&#13;d");
}

TEST_CASE("base64 pads to whole quadruples, as RFC 4648's examples", "[core][text]") {
    CHECK(base64("") == "");
    CHECK(base64("f") == "Zg==");
    CHECK(base64("fo") == "Zm8=");
    CHECK(base64("foo") == "Zm9v");
    CHECK(base64("foob") == "Zm9vYg==");
    CHECK(base64("foobar") == "Zm9vYmFy");
    CHECK(base64(std::string("\xff\x00\x80", 3)) == "/wCA");
}
