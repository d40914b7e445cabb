#include <catch2/catch.hpp>

#include "io/xml_error.h"

using namespace ib;

TEST_CASE("tinyxml2's errors read as plain words", "[io][xml]") {
    tinyxml2::XMLDocument doc;
    REQUIRE(doc.Parse("<svg><g></svg>") != tinyxml2::XML_SUCCESS);
    CHECK(xml_error_text(doc) == "malformed XML: mismatched element");
    REQUIRE(doc.Parse("") != tinyxml2::XML_SUCCESS);
    CHECK(xml_error_text(doc) == "malformed XML: empty document");
}
