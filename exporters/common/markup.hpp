// Text for HTML and SVG (XML) documents.
#pragma once
#include <string>
#include <string_view>

namespace sgv::exporters::common {

// & < > " ' as entities: safe in element content and in quoted attribute values.
std::string escape(std::string_view text);

}  // namespace sgv::exporters::common
