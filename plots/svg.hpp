// What every picture of plots/ shares: escaping text for SVG, one palette, tick
// steps, and a width estimate for laying text out without a font engine.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace mrta::plots {

// `text` with &, <, > and " escaped, for element text and attribute values.
std::string svg_escape(std::string_view text);

// Tableau 10: distinguishable and readable on white; robot k is colour k mod 10
// in every picture (route maps, rollouts), so one robot keeps its colour.
inline constexpr std::array<const char*, 10> tableau10 = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                                          "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
inline const char* robot_colour(int robot) { return tableau10[static_cast<std::size_t>(robot) % tableau10.size()]; }

// A "nice" tick step (1, 2 or 5 × 10^k) giving about `count` ticks over `span`; 1 when span <= 0.
double tick_step(double span, int count);

// The width of `text` at `font_size` px in a sans-serif face, estimated at 0.6 em
// per character (digits and lower case; UTF-8 continuation bytes not counted), px.
double text_width(std::string_view text, double font_size);

// The opening <svg> tag of a `width` × `height` px picture with a white background.
std::string svg_open(double width, double height, int font_size = 12);

}  // namespace mrta::plots
