// Property and fuzz tests of the scan stream parser: outside bytes must never crash or hang
// it, and it must find its way back to the frames after garbage or lost bytes.
#include <gtest/gtest.h>

#include <random>

#include "lidar/rplidar_protocol.hpp"
#include "lidar/scan_stream_parser.hpp"

using namespace slamnav::rplidar;

namespace {

// `count` frames of `type`: a slow sweep at a constant 1234 mm.
std::vector<uint8_t> clean_stream(uint8_t type, int count) {
  std::vector<uint8_t> out;
  const size_t size = scan_frame_size(type);
  const size_t per = samples_per_frame(type);
  for (int f = 0; f < count; ++f) {
    std::vector<uint8_t> frame(size);
    const double start_deg = std::fmod(f * per * 0.25, 360.0);
    const auto q6 = static_cast<uint16_t>(std::lround(start_deg * 64));
    if (type == ans::kMeasurement) {
      Measurement m;
      m.angle_deg = static_cast<float>(start_deg);
      m.distance_mm = 1234;
      m.quality = 188;
      m.start = f % 1440 == 0;
      encode_standard_node(m, frame.data());
    } else if (type == ans::kCapsuled) {
      ExpressSample s[32];
      for (auto& x : s) x = {1234, 0};
      encode_express_capsule(q6, f == 0, s, frame.data());
    } else if (type == ans::kDenseCapsuled) {
      uint16_t d[40];
      for (auto& x : d) x = 1234;
      encode_dense_capsule(q6, f == 0, d, frame.data());
    } else {
      uint32_t d[96];
      for (auto& x : d) x = 1234;
      encode_ultra_capsule(q6, f == 0, d, 1234, frame.data());
    }
    out.insert(out.end(), frame.begin(), frame.end());
  }
  return out;
}

const uint8_t kTypes[] = {ans::kMeasurement, ans::kCapsuled, ans::kUltraCapsuled,
                          ans::kDenseCapsuled};

}  // namespace

TEST(ScanStreamParser, CleanStreamInArbitraryChunks) {
  std::mt19937 rng(11);
  for (uint8_t type : kTypes) {
    const auto stream = clean_stream(type, 200);
    ScanStreamParser parser(type);
    std::vector<Measurement> out;
    for (size_t pos = 0; pos < stream.size();) {
      const size_t chunk = std::min<size_t>(1 + rng() % 300, stream.size() - pos);
      parser.feed(stream.data() + pos, chunk, out);
      pos += chunk;
    }
    EXPECT_EQ(parser.stats().frames, 200u) << int(type);
    EXPECT_EQ(parser.stats().bad_frames, 0u) << int(type);
    // Capsules yield the samples of every capsule but the last (it waits for its successor).
    const size_t expected = type == ans::kMeasurement ? 200 : 199 * samples_per_frame(type);
    EXPECT_EQ(out.size(), expected) << int(type);
    for (const auto& m : out) ASSERT_NEAR(m.distance_mm, 1234.0f, 2.0f);
  }
}

TEST(ScanStreamParser, RandomBytesNeverCrashAndAreCountedAsBad) {
  std::mt19937 rng(5);
  for (uint8_t type : kTypes) {
    ScanStreamParser parser(type);
    std::vector<Measurement> out;
    std::vector<uint8_t> noise(100000);
    for (auto& b : noise) b = static_cast<uint8_t>(rng());
    parser.feed(noise.data(), noise.size(), out);
    EXPECT_GT(parser.stats().skipped_bytes, 0u);
    for (const auto& m : out) {
      ASSERT_GE(m.angle_deg, 0.0f);
      ASSERT_LT(m.angle_deg, 360.0f);
    }
    if (type != ans::kMeasurement) {
      // Sync nibbles and checksum are 16 bits: about one window in 65536 passes by chance,
      // and a start angle >= 360 degrees rejects about a third of those.
      EXPECT_LT(parser.stats().frames, 10u) << "capsule checksums reject noise";
    }
  }
}

TEST(ScanStreamParser, ResynchronisesAfterGarbageAndLostBytes) {
  std::mt19937 rng(9);
  for (uint8_t type : kTypes) {
    const size_t size = scan_frame_size(type);
    auto stream = clean_stream(type, 400);
    // Damage 20 places: insert junk or delete a byte, never touching the last 50 frames.
    for (int k = 0; k < 20; ++k) {
      const size_t at = (rng() % 300) * size + rng() % size;
      if (k % 2) {
        stream.erase(stream.begin() + static_cast<std::ptrdiff_t>(at));
      } else {
        std::vector<uint8_t> junk(1 + rng() % 16);
        for (auto& b : junk) b = static_cast<uint8_t>(rng());
        stream.insert(stream.begin() + static_cast<std::ptrdiff_t>(at), junk.begin(), junk.end());
      }
    }
    ScanStreamParser parser(type);
    std::vector<Measurement> out;
    parser.feed(stream.data(), stream.size(), out);
    EXPECT_GT(parser.stats().bad_frames, 0u) << int(type);
    EXPECT_LE(parser.stats().bad_frames, 20u + 20u) << int(type);
    // The tail after the last damage decodes completely.
    EXPECT_GE(parser.stats().frames, 400u - 20u * 3u) << int(type);
  }
}

TEST(ScanStreamParser, MutatedCapsulesAreNeverDecoded) {
  std::mt19937 rng(13);
  for (uint8_t type : {ans::kCapsuled, ans::kUltraCapsuled, ans::kDenseCapsuled}) {
    auto stream = clean_stream(type, 100);
    const size_t size = scan_frame_size(type);
    for (size_t f = 0; f < 100; f += 2) stream[f * size + 2 + rng() % (size - 2)] ^= 0x01;
    ScanStreamParser parser(type);
    std::vector<Measurement> out;
    parser.feed(stream.data(), stream.size(), out);
    for (const auto& m : out) ASSERT_NEAR(m.distance_mm, 1234.0f, 2.0f) << int(type);
    EXPECT_LE(parser.stats().frames, 50u) << int(type);
  }
}

TEST(ScanStreamParser, RejectsNonScanAnswerType) {
  EXPECT_THROW(ScanStreamParser{ans::kHealth}, std::invalid_argument);
}
