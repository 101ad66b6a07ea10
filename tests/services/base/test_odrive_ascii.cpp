#include <gtest/gtest.h>

#include <random>

#include "base/odrive_ascii.hpp"

using namespace slamnav::odrive;

TEST(OdriveAscii, ChecksumIsXorOfTheCommand) {
  EXPECT_EQ(checksum("f 0"), 'f' ^ ' ' ^ '0');
  EXPECT_EQ(frame("f 0", false), "f 0\n");
  EXPECT_EQ(frame("f 0", true), "f 0*" + std::to_string('f' ^ ' ' ^ '0') + "\n");
}

TEST(OdriveAscii, ParseLineHandlesChecksumsAndComments) {
  const auto framed = frame("v 1 2.5 0", true);
  auto parsed = parse_line(framed.substr(0, framed.size() - 1));
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->body, "v 1 2.5 0");
  EXPECT_TRUE(parsed->had_checksum);
  parsed = parse_line("  r vbus_voltage ; what is the bus at\r");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->body, "r vbus_voltage");
  EXPECT_FALSE(parsed->had_checksum);
  EXPECT_FALSE(parse_line("f 0*12"));  // wrong checksum
  EXPECT_FALSE(parse_line("f 0*x"));
  EXPECT_FALSE(parse_line("   ; only a comment"));
}

TEST(OdriveAscii, EverySingleCharacterChangeBreaksTheChecksum) {
  const std::string body = "0.123456 -1.500000";
  const std::string line = frame(body, true).substr(0, frame(body, true).size() - 1);
  for (size_t i = 0; i < body.size(); ++i) {
    std::string changed = line;
    changed[i] = static_cast<char>(changed[i] ^ 0x04);
    EXPECT_FALSE(parse_line(changed)) << changed;
  }
}

TEST(OdriveAscii, SplitterJoinsPartialLinesAndDropsOverlongOnes) {
  LineSplitter splitter;
  std::vector<std::string> lines;
  const std::string a = "1.0 2.0\n3.0";
  const std::string b = " 4.0\n";
  splitter.feed(reinterpret_cast<const uint8_t*>(a.data()), a.size(), lines);
  EXPECT_EQ(lines, (std::vector<std::string>{"1.0 2.0"}));
  splitter.feed(reinterpret_cast<const uint8_t*>(b.data()), b.size(), lines);
  EXPECT_EQ(lines.back(), "3.0 4.0");
  const std::string junk(1000, 'x');
  splitter.feed(reinterpret_cast<const uint8_t*>(junk.data()), junk.size(), lines);
  const std::string next = "\nok\n";
  splitter.feed(reinterpret_cast<const uint8_t*>(next.data()), next.size(), lines);
  EXPECT_EQ(lines.back(), "ok");
  EXPECT_EQ(splitter.overlong_lines(), 1u);
}

TEST(OdriveAscii, NumbersMustBeWholeAndFinite) {
  EXPECT_EQ(parse_number("-1.25"), -1.25);
  EXPECT_FALSE(parse_number("1.2.3"));
  EXPECT_FALSE(parse_number("nan"));
  EXPECT_FALSE(parse_number("inf"));
  EXPECT_FALSE(parse_number("12abc"));
  EXPECT_FALSE(parse_number(""));
}

TEST(OdriveAscii, RandomBytesNeverCrashTheParsers) {
  std::mt19937 rng(21);
  LineSplitter splitter;
  std::vector<std::string> lines;
  for (int round = 0; round < 200; ++round) {
    std::vector<uint8_t> bytes(1 + rng() % 400);
    for (auto& b : bytes) b = static_cast<uint8_t>(rng() % 7 == 0 ? '\n' : rng());
    splitter.feed(bytes.data(), bytes.size(), lines);
  }
  size_t accepted = 0;
  for (const auto& line : lines) {
    ASSERT_LE(line.size(), LineSplitter::kMaxLine);
    if (const auto p = parse_line(line)) {
      ++accepted;
      for (const auto& w : split_words(p->body)) parse_number(w);
    }
  }
  EXPECT_GT(lines.size(), 100u);
  EXPECT_GT(accepted, 0u);  // lines without '*' are accepted as they are
}
