// The JSON reading layer (core/json_read.h): every refusal names the file, the key and what was
// expected; integers are range-checked, never cast.
#include "core/json_read.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"

using namespace cohbench;

namespace {
/// The message of the InvalidParameter that `f` throws ("" if it throws none).
template <class F>
std::string message(F f) {
  try {
    f();
  } catch (const InvalidParameter& e) {
    return e.what();
  }
  return "";
}
bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }
}  // namespace

TEST(JsonRead, TruncatedDocumentNamesFileLineAndColumn) {
  const std::string text = "{\n  \"a\": [1, 2,\n";
  const std::string m = message([&] { parse_json_text(text, "run/checkpoint.json"); });
  EXPECT_TRUE(has(m, "run/checkpoint.json: not valid JSON at line 3, column 1")) << m;
  EXPECT_TRUE(has(m, "truncated")) << m;
  EXPECT_FALSE(has(m, "[json.exception")) << m;  // nlohmann's prefix is not the user's business
  const std::string bad = message([] { parse_json_text("{\"a\": 1,, \"b\": 2}", "x.json"); });
  EXPECT_TRUE(has(bad, "x.json: not valid JSON at line 1, column 9")) << bad;
  EXPECT_FALSE(has(bad, "truncated")) << bad;
  EXPECT_TRUE(has(message([] { parse_json_text("  \n", "e.json"); }), "e.json: empty"));
  // valid syntax, but a number no double holds (nlohmann throws out_of_range, not parse_error;
  // found by fuzz_checkpoint)
  EXPECT_EQ(message([] { parse_json_text("{\"x\": 1e400}", "big.json"); }),
            "big.json: not valid JSON: number overflow parsing '1e400'");
}

TEST(JsonRead, MissingKeyNamesThePointer) {
  const Json j = Json::parse(R"({"dem": {"x": [1.0]}})");
  const JsonIn in(j, "c.json");
  const std::string m = message([&] { in.at("dem").at("step"); });
  EXPECT_EQ(m, "c.json: /dem: key \"step\" is missing");
  EXPECT_EQ(message([&] { in.at("dem").at("x").at(3); }), "c.json: /dem/x: element 3 is missing (the array has 1)");
  EXPECT_EQ(message([&] { in.at("dem").at("x").at("y"); }),
            "c.json: /dem/x: expected an object with key \"y\", found array of 1 elements");
}

TEST(JsonRead, WrongTypeNamesExpectedAndFound) {
  const Json j = Json::parse(R"({"step": "12", "flag": 1, "v": [1.5, "2", 3], "s": 7, "a": [1, 2]})");
  const JsonIn in(j, "c.json");
  EXPECT_EQ(message([&] { in.at("step").get<std::int64_t>(); }),
            "c.json: /step: expected an integer in [-9223372036854775808, 9223372036854775807], found string \"12\"");
  EXPECT_EQ(message([&] { in.at("flag").get<bool>(); }), "c.json: /flag: expected true or false, found number 1");
  EXPECT_EQ(message([&] { in.at("v").get<std::vector<double>>(); }), "c.json: /v/1: expected a number, found string \"2\"");
  EXPECT_EQ(message([&] { in.at("s").get<std::string>(); }), "c.json: /s: expected a string, found number 7");
  EXPECT_EQ(message([&] { (in.at("a").get<std::array<int, 3>>()); }),
            "c.json: /a: expected an array of 3 elements, found array of 2 elements");
  // pointer tokens are escaped as RFC 6901 says
  const Json k = Json::parse(R"({"a/b": {"c~d": true}})");
  EXPECT_EQ(message([&] { JsonIn(k, "k.json").at("a/b").at("c~d").get<double>(); }),
            "k.json: /a~1b/c~0d: expected a number, found boolean true");
}

TEST(JsonRead, IntegersAreRangeCheckedNotCast) {
  const Json j = Json::parse(R"({"big": 1e300, "neg": -1, "frac": 2.5, "whole": 3.0, "u": 18446744073709551615, "i": 4000000000})");
  const JsonIn in(j, "c.json");
  EXPECT_TRUE(has(message([&] { in.at("big").get<std::int64_t>(); }), "found number 1e+300"));
  EXPECT_TRUE(has(message([&] { in.at("neg").get<std::uint64_t>(); }), "expected an integer in [0, 18446744073709551615]"));
  EXPECT_TRUE(has(message([&] { in.at("frac").get<int>(); }), "found number 2.5"));
  EXPECT_EQ(in.at("whole").get<int>(), 3);
  EXPECT_EQ(in.at("u").get<std::uint64_t>(), 18446744073709551615ull);
  EXPECT_TRUE(has(message([&] { in.at("u").get<std::int64_t>(); }), "/u: expected an integer"));
  EXPECT_TRUE(has(message([&] { in.at("i").get<int>(); }), "/i: expected an integer in [-2147483648, 2147483647]"));
  EXPECT_EQ(in.at("i").get<std::int64_t>(), 4000000000);
}

TEST(JsonRead, ValuesIterationAndExactDoubles) {
  const Json j = Json::parse(R"({"xs": [0.1, 1e-300, 5e-324], "ps": [[0, 1], [2, "3"]], "n": 2})");
  const JsonIn in(j, "c.json");
  const auto xs = in.at("xs").get<std::vector<double>>();
  ASSERT_EQ(xs.size(), 3u);
  EXPECT_EQ(xs[0], 0.1);
  EXPECT_EQ(xs[2], 5e-324);
  EXPECT_EQ(in.value("n", 7), 2);
  EXPECT_EQ(in.value("absent", 7), 7);
  EXPECT_TRUE(has(message([&] { in.value("xs", 7); }), "/xs: expected an integer"));
  std::vector<std::string> where;
  std::string m;
  try {
    for (const JsonIn p : in.at("ps")) {
      where.push_back(p.pointer());
      p.get<std::array<int, 2>>();
    }
  } catch (const InvalidParameter& e) {
    m = e.what();
  }
  EXPECT_EQ(where, (std::vector<std::string>{"/ps/0", "/ps/1"}));
  EXPECT_EQ(m, "c.json: /ps/1/1: expected an integer in [-2147483648, 2147483647], found string \"3\"");
  EXPECT_TRUE(has(message([&] { for (const JsonIn x : in.at("n")) (void)x; }), "/n: expected an array, found number 2"));
}
