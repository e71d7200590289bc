// A syntax error in a JSON input is one path:line:column line (report/json_text.h).
#include "report/json_text.h"

#include <gtest/gtest.h>

namespace depbench::report {
namespace {

TEST(LineColumn, CountsLinesAndBytesFromOne) {
  const std::string text = "ab\ncd\n\nef";
  EXPECT_EQ(LineColumn(text, 0), std::make_pair(std::size_t{1}, std::size_t{1}));  // 'a'
  EXPECT_EQ(LineColumn(text, 2), std::make_pair(std::size_t{1}, std::size_t{3}));  // the '\n'
  EXPECT_EQ(LineColumn(text, 3), std::make_pair(std::size_t{2}, std::size_t{1}));  // 'c'
  EXPECT_EQ(LineColumn(text, 6), std::make_pair(std::size_t{3}, std::size_t{1}));  // empty line
  EXPECT_EQ(LineColumn(text, 8), std::make_pair(std::size_t{4}, std::size_t{2}));  // 'f'
  // Past the end: just after the last byte.
  EXPECT_EQ(LineColumn(text, 99), std::make_pair(std::size_t{4}, std::size_t{3}));
}

TEST(ParseJsonText, GoodTextParses) {
  nlohmann::json j;
  std::string error = "untouched";
  ASSERT_TRUE(ParseJsonText("a.json", "{\"k\": [1, 2]}", &j, &error));
  EXPECT_EQ(j.at("k").at(1).get<int>(), 2);
  EXPECT_EQ(error, "untouched");
}

TEST(ParseJsonText, ASyntaxErrorNamesTheLineAndColumnOfTheBadByte) {
  nlohmann::json j;
  std::string error;
  // Line 2 is `  "scenario": x`: the x is byte 15 of it.
  EXPECT_FALSE(ParseJsonText("d/run.json", "{\n  \"scenario\": x\n}\n", &j, &error));
  EXPECT_EQ(error.rfind("d/run.json:2:15: not valid JSON: syntax error while parsing value", 0), 0u)
      << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  // A file cut short: the position is its end.
  EXPECT_FALSE(ParseJsonText("cut.json", "[1,\n2,", &j, &error));
  EXPECT_EQ(error.rfind("cut.json:2:3: not valid JSON: ", 0), 0u) << error;
  EXPECT_FALSE(ParseJsonText("empty.json", "", &j, &error));
  EXPECT_EQ(error.rfind("empty.json:1:1: not valid JSON: ", 0), 0u) << error;
}

}  // namespace
}  // namespace depbench::report
