// One wording for tinyxml2's parse errors ("malformed XML: mismatched element").
#pragma once

#include <cctype>
#include <string>

#include <tinyxml2.h>

namespace ib {

inline std::string xml_error_text(const tinyxml2::XMLDocument& doc) {
    // "XML_ERROR_MISMATCHED_ELEMENT" -> "mismatched element".
    std::string what = tinyxml2::XMLDocument::ErrorIDToName(doc.ErrorID());
    if (what.rfind("XML_ERROR_", 0) == 0) what = what.substr(10);
    for (char& c : what) c = c == '_' ? ' ' : char(std::tolower(static_cast<unsigned char>(c)));
    return "malformed XML: " + what;
}

}  // namespace ib
