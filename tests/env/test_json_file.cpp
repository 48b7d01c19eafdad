// The bounded JSON reader (env/json_file.hpp): nesting deeper than 64 levels is
// refused while parsing (text and CBOR), messages quote at most a short prefix
// of a value, and output with invalid UTF-8 is replaced rather than thrown.
#include <gtest/gtest.h>

#include <fstream>

#include "env/json_file.hpp"
#include "test_support.hpp"

namespace mrta {
namespace {

using nlohmann::json;
using test::error_of;

std::string nested(int depth) { return std::string(static_cast<std::size_t>(depth), '[') + std::string(static_cast<std::size_t>(depth), ']'); }

TEST(JsonFile, NestingUpToTheLimitParsesAndDeeperIsRefused) {
  EXPECT_EQ(error_of([] { parse_json_text(nested(max_json_depth), "ok.json"); }), "(no error)");
  EXPECT_EQ(error_of([] { parse_json_text(nested(max_json_depth + 1), "deep.json"); }),
            "deep.json: JSON nested deeper than 64 levels");
  // A million levels would overflow the stack of a recursive dump or destructor: refused at level 65.
  EXPECT_EQ(error_of([] { parse_json_text(std::string(1'000'000, '['), "huge.json"); }),
            "huge.json: JSON nested deeper than 64 levels");
  EXPECT_EQ(error_of([] { parse_json_text(R"({"a": )" + nested(80) + "}", "obj.json"); }),
            "obj.json: JSON nested deeper than 64 levels");
}

TEST(JsonFile, CborIsBoundedToo) {
  std::vector<std::uint8_t> deep(100'000, 0x81);  // arrays of one element, nested
  deep.push_back(0x01);
  EXPECT_EQ(error_of([&] { parse_cbor(deep, "s.state"); }), "s.state: JSON nested deeper than 64 levels");
  const auto fine = json::to_cbor(json{{"step", 3}, {"m", {1.5, 2.5}}});
  EXPECT_EQ(parse_cbor(fine, "s.state")["step"], 3);
  const std::vector<std::uint8_t> truncated(fine.begin(), fine.begin() + 5);
  EXPECT_NE(error_of([&] { parse_cbor(truncated, "t.state"); }).find("t.state: invalid CBOR: "), std::string::npos);
}

TEST(JsonFile, InvalidJsonNamesTheFileAndPosition) {
  const auto dir = test::scratch_dir("json-file");
  std::ofstream(dir / "bad.json") << "{\"a\": }";
  const std::string message = error_of([&] { parse_json_file(dir / "bad.json"); });
  EXPECT_EQ(message.rfind((dir / "bad.json").string() + ": invalid JSON: parse error at line 1, column 7: syntax error", 0), 0u) << message;
  std::filesystem::remove_all(dir);
}

TEST(JsonFile, ExcerptsAreShortAndNeverThrow) {
  EXPECT_EQ(json_excerpt(json(42)), "42");
  EXPECT_EQ(json_excerpt(json::array({1, 2, 3})), "an array of 3");
  EXPECT_EQ(json_excerpt(json::object({{"a", 1}})), "an object of 1 keys");
  const std::string shown = json_excerpt(json(std::string(10'000, 'x')));
  EXPECT_EQ(shown, "\"" + std::string(36, 'x') + "...");
  EXPECT_LE(json_excerpt(json(std::string(100, '\xC3') + "\xA9")).size(), 40u);
  EXPECT_EQ(json_excerpt(json(std::string("caf\xE9"))), "\"caf\xEF\xBF\xBD\"");  // Latin-1 é replaced
}

TEST(JsonFile, DumpReplacesInvalidUtf8) {
  const json name = {{"instance", std::string("k\xFFroA")}};
  EXPECT_THROW(static_cast<void>(name.dump()), json::type_error);
  EXPECT_EQ(dump_json(name), "{\"instance\":\"k\xEF\xBF\xBDroA\"}");
}

}  // namespace
}  // namespace mrta
