#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lidar/rplidar_protocol.hpp"

using namespace slamnav::rplidar;

TEST(RplidarRequest, PlainAndPayloadCommands) {
  EXPECT_EQ(encode_request(cmd::kGetHealth), (std::vector<uint8_t>{0xA5, 0x52}));
  // Express scan, legacy mode: A5 82 05 00 00 00 00 00 and XOR checksum 0x22.
  EXPECT_EQ(encode_request(cmd::kExpressScan, {0, 0, 0, 0, 0}),
            (std::vector<uint8_t>{0xA5, 0x82, 0x05, 0, 0, 0, 0, 0, 0x22}));
  const auto pwm = encode_request(cmd::kMotorPwm, {0x94, 0x02});  // 660
  EXPECT_EQ(pwm,
            (std::vector<uint8_t>{0xA5, 0xF0, 0x02, 0x94, 0x02, 0xA5 ^ 0xF0 ^ 0x02 ^ 0x94 ^ 0x02}));
}

TEST(RplidarDescriptor, KnownScanDescriptorAndRoundTrip) {
  // The SCAN answer descriptor every RPLIDAR sends: A5 5A 05 00 00 40 81.
  const uint8_t scan[7] = {0xA5, 0x5A, 0x05, 0x00, 0x00, 0x40, 0x81};
  Descriptor d;
  ASSERT_TRUE(decode_descriptor(scan, d));
  EXPECT_EQ(d.size, 5u);
  EXPECT_EQ(d.send_mode, 1);
  EXPECT_EQ(d.type, ans::kMeasurement);
  uint8_t out[7];
  encode_descriptor({132, 1, ans::kUltraCapsuled}, out);
  ASSERT_TRUE(decode_descriptor(out, d));
  EXPECT_EQ(d.size, 132u);
  EXPECT_EQ(d.type, ans::kUltraCapsuled);
  out[1] = 0x5B;
  EXPECT_FALSE(decode_descriptor(out, d));
}

TEST(RplidarStandardNode, RoundTripAndValidation) {
  Measurement m;
  m.angle_deg = 123.453125f;  // a multiple of 1/64
  m.distance_mm = 2345.25f;   // a multiple of 1/4
  m.quality = 47 << 2;
  m.start = true;
  uint8_t node[5];
  encode_standard_node(m, node);
  Measurement back;
  ASSERT_TRUE(decode_standard_node(node, back));
  EXPECT_FLOAT_EQ(back.angle_deg, m.angle_deg);
  EXPECT_FLOAT_EQ(back.distance_mm, m.distance_mm);
  EXPECT_EQ(back.quality, m.quality);
  EXPECT_TRUE(back.start);

  uint8_t bad[5];
  std::copy(node, node + 5, bad);
  bad[1] &= 0xFE;  // check bit cleared
  EXPECT_FALSE(decode_standard_node(bad, back));
  std::copy(node, node + 5, bad);
  bad[0] |= 0x3;  // start and not-start both set
  EXPECT_FALSE(decode_standard_node(bad, back));
}

TEST(RplidarVarBitScale, EncodeDecodeWithinOneStep) {
  for (uint32_t mm = 0; mm < 28000; mm += 7) {
    uint32_t level = 0;
    const uint32_t decoded = varbitscale_decode(varbitscale_encode(mm), level);
    EXPECT_LE(decoded, mm) << mm;
    EXPECT_LT(mm - decoded, 1u << level) << mm;
  }
  uint32_t level = 0;
  EXPECT_EQ(varbitscale_decode(512, level), 512u);
  EXPECT_EQ(level, 1u);
  EXPECT_EQ(varbitscale_decode(3328, level), 16384u);
  EXPECT_EQ(level, 4u);
}

namespace {

// Two consecutive capsules of `type` with samples at distance f(i), spanning 360*k/n degrees.
template <class Encode>
std::vector<Measurement> decode_pair(uint8_t type, double start_deg, double span_deg,
                                     Encode encode) {
  const size_t size = scan_frame_size(type);
  std::vector<uint8_t> a(size), b(size);
  encode(static_cast<uint16_t>(std::lround(start_deg * 64)), 0, a.data());
  encode(static_cast<uint16_t>(std::lround((start_deg + span_deg) * 64)), 1, b.data());
  EXPECT_TRUE(capsule_is_valid(a.data(), size));
  CapsuleDecoder decoder(type);
  std::vector<Measurement> out;
  decoder.push(a.data(), out);
  EXPECT_TRUE(out.empty()) << "the first capsule needs the next one's start angle";
  decoder.push(b.data(), out);
  return out;
}

}  // namespace

TEST(RplidarCapsules, ExpressAnglesInterpolateAndSubtractCompensation) {
  const auto out = decode_pair(ans::kCapsuled, 10.0, 8.0, [](uint16_t q6, int, uint8_t* p) {
    ExpressSample s[32];
    for (int i = 0; i < 32; ++i)
      s[i] = {static_cast<uint16_t>(1000 + 10 * i), static_cast<uint8_t>(i % 48)};
    encode_express_capsule(q6, false, s, p);
  });
  ASSERT_EQ(out.size(), 32u);
  for (int i = 0; i < 32; ++i) {
    EXPECT_FLOAT_EQ(out[i].distance_mm, 1000.0f + 10.0f * i);
    EXPECT_NEAR(out[i].angle_deg, 10.0 + 8.0 * i / 32.0 - (i % 48) / 8.0, 1e-3) << i;
  }
}

TEST(RplidarCapsules, DenseCarriesFortyDistances) {
  // 359.05 is 359.046875 after q6 quantisation: the 11th sample is the first past 0 degrees.
  const double start = std::lround(359.05 * 64) / 64.0;
  const auto out = decode_pair(ans::kDenseCapsuled, start, 4.0, [](uint16_t q6, int, uint8_t* p) {
    uint16_t d[40];
    for (int i = 0; i < 40; ++i) d[i] = static_cast<uint16_t>(500 + i);
    encode_dense_capsule(q6, false, d, p);
  });
  ASSERT_EQ(out.size(), 40u);
  int starts = 0;
  for (int i = 0; i < 40; ++i) {
    EXPECT_FLOAT_EQ(out[i].distance_mm, 500.0f + i);
    const double expected = std::fmod(start + 4.0 * i / 40.0, 360.0);
    EXPECT_NEAR(out[i].angle_deg, expected, 1e-3) << i;
    starts += out[i].start;
  }
  EXPECT_EQ(starts, 1) << "exactly one sample crosses 0 degrees";
  EXPECT_TRUE(out[10].start);
}

TEST(RplidarCapsules, UltraPredictionsReproduceSmoothRanges) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    uint32_t d[96];
    const double base = 300.0 + 20000.0 * (trial / 50.0);
    for (int i = 0; i < 96; ++i) d[i] = static_cast<uint32_t>(base + 3.0 * i + rng() % 5);
    const auto out = decode_pair(
        ans::kUltraCapsuled, 100.0, 6.0,
        [&](uint16_t q6, int, uint8_t* p) { encode_ultra_capsule(q6, false, d, d[0], p); });
    ASSERT_EQ(out.size(), 96u);
    for (int i = 0; i < 96; ++i) {
      uint32_t level = 0;
      varbitscale_decode(varbitscale_encode(d[i]), level);
      // Majors are quantised down by the scale; predictions round to its step.
      EXPECT_NEAR(out[i].distance_mm, d[i], 1 << (level + 1))
          << "trial " << trial << " sample " << i;
      EXPECT_NEAR(out[i].angle_deg, 100.0 + 6.0 * i / 96.0, 1e-3);
    }
  }
}

TEST(RplidarCapsules, UltraMarksUnpredictableSamplesAsNoReturn) {
  uint32_t d[96];
  for (int i = 0; i < 96; ++i) d[i] = (i % 3 == 1) ? 0 : 2000;  // holes and a jump are legal
  d[4] = 9000;                                                  // too far from its base to predict
  const auto out = decode_pair(ans::kUltraCapsuled, 0.0, 6.0, [&](uint16_t q6, int, uint8_t* p) {
    encode_ultra_capsule(q6, false, d, 2000, p);
  });
  ASSERT_EQ(out.size(), 96u);
  EXPECT_EQ(out[1].distance_mm, 0.0f);
  EXPECT_EQ(out[4].distance_mm, 0.0f);
  EXPECT_NEAR(out[3].distance_mm, 2000.0f, 4.0f);
}

TEST(RplidarCapsules, ChecksumCatchesEverySingleByteChange) {
  uint16_t d[40] = {};
  std::vector<uint8_t> capsule(84);
  encode_dense_capsule(100, false, d, capsule.data());
  for (size_t i = 0; i < capsule.size(); ++i) {
    auto copy = capsule;
    copy[i] ^= 0x10;
    EXPECT_FALSE(capsule_is_valid(copy.data(), copy.size())) << "byte " << i;
  }
}
