#include "env/json_file.hpp"

#include "env/text_parse.hpp"

namespace mrta {

namespace {
using nlohmann::json;

// nlohmann's DOM builder, refusing to open an array or object deeper than max_json_depth.
class BoundedSax : public nlohmann::detail::json_sax_dom_parser<json> {
 public:
  BoundedSax(json& root, const std::string& source) : json_sax_dom_parser(root), source_(source) {}
  bool start_object(std::size_t size) { return enter() && json_sax_dom_parser::start_object(size); }
  bool start_array(std::size_t size) { return enter() && json_sax_dom_parser::start_array(size); }
  bool end_object() { return leave() && json_sax_dom_parser::end_object(); }
  bool end_array() { return leave() && json_sax_dom_parser::end_array(); }

 private:
  bool enter() {
    if (++depth_ > max_json_depth)
      text::fail(source_, 0, "JSON nested deeper than " + std::to_string(max_json_depth) + " levels");
    return true;
  }
  bool leave() {
    --depth_;
    return true;
  }
  const std::string& source_;
  int depth_ = 0;
};

// Drops nlohmann's "[json.exception.parse_error.101] " tag; keeps its line, column or bad number.
std::string without_tag(const std::string& what) {
  const auto tag_end = what.find("] ");
  return tag_end == std::string::npos ? what : what.substr(tag_end + 2);
}

template <class Input>
json parse_bounded(Input&& input, json::input_format_t format, const std::string& source, const char* kind) {
  json result;
  BoundedSax sax(result, source);
  try {
    json::sax_parse(std::forward<Input>(input), &sax, format);
  } catch (const json::exception& e) {
    text::fail(source, 0, std::string("invalid ") + kind + ": " + without_tag(e.what()));
  }
  return result;
}
}  // namespace

json parse_json_text(std::string_view text, const std::string& source) {
  return parse_bounded(text, json::input_format_t::json, source, "JSON");
}

json parse_json_file(const std::filesystem::path& path) { return parse_json_text(text::read_file(path), path.string()); }

json parse_cbor(std::span<const std::uint8_t> bytes, const std::string& source) {
  return parse_bounded(bytes, json::input_format_t::cbor, source, "CBOR");
}

std::string json_excerpt(const json& value) {
  if (value.is_array()) return "an array of " + std::to_string(value.size());
  if (value.is_object()) return "an object of " + std::to_string(value.size()) + " keys";
  std::string shown = dump_json(value);
  if (shown.size() > 40) {
    std::size_t cut = 37;
    while (cut > 0 && (static_cast<unsigned char>(shown[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    shown = shown.substr(0, cut) + "...";
  }
  return shown;
}

std::string dump_json(const json& value, int indent) {
  return value.dump(indent, ' ', false, json::error_handler_t::replace);
}

}  // namespace mrta
