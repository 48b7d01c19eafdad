// Text inside SVG pictures (route maps, training curves, bench charts): `text`
// with &, <, > and " escaped, for element text and attribute values.
#pragma once

#include <string>
#include <string_view>

namespace mrta {

std::string svg_escape(std::string_view text);

}  // namespace mrta
