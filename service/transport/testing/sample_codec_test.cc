// Both adapters' sample codecs (the fuzz targets' way into each vendor's type support): what a
// writer sends decodes to what it sent, and bytes a reader would drop are refused naming why.
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "service/transport/cyclonedds/sample_codec.h"
#include "service/transport/fastdds/sample_codec.h"
#include "service/transport/testing/test_messages.h"

namespace placegraph::transport::testing {
namespace {

struct Codec {
  std::string name;
  std::function<Result<WireMessage>(size_t, std::string_view)> decode;
  std::function<std::string(const WireMessage&)> encode;
};

class SampleCodec : public ::testing::TestWithParam<Codec> {};

TEST_P(SampleCodec, AnEncodedKeyframeDecodesToTheSameKeyframe) {
  const core::Keyframe sent = MakeKeyframe(42, 3);
  auto decoded = GetParam().decode(kWireIndex<core::Keyframe>, GetParam().encode(sent));
  ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
  ExpectSameKeyframe(std::get<core::Keyframe>(*decoded), sent);
}

TEST_P(SampleCodec, ATruncatedSampleIsUndecodable) {
  std::string bytes = GetParam().encode(MakeKeyframe(42, 3));
  bytes.resize(bytes.size() / 2);
  auto decoded = GetParam().decode(kWireIndex<core::Keyframe>, bytes);
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoded.status().message(), "malformed CDR");
}

TEST_P(SampleCodec, BytesShorterThanTheEncapsulationHeaderAreUndecodable) {
  EXPECT_FALSE(GetParam().decode(kWireIndex<core::Scan>, "").ok());
  EXPECT_FALSE(GetParam().decode(kWireIndex<core::Scan>, std::string("\0\1", 2)).ok());
}

INSTANTIATE_TEST_SUITE_P(
    Vendors, SampleCodec,
    ::testing::Values(Codec{"FastDds", fastdds::DecodeSample, fastdds::EncodeSample},
                      Codec{"CycloneDds", cyclonedds::DecodeSample, cyclonedds::EncodeSample}),
    [](const auto& info) { return info.param.name; });

// The Fast DDS adapter reads the ids from the bytes itself (fastddsgen's would cut them).
TEST(FastDdsSampleCodec, AnIdWithoutItsClosingNulIsUndecodable) {
  std::string bytes = fastdds::EncodeSample(MakeKeyframe(42, 0));
  // Header (4), map id length (4), "floor-3" and its NUL: make the NUL a letter.
  ASSERT_EQ(bytes[8 + 7], '\0');
  bytes[8 + 7] = 'x';
  auto decoded = fastdds::DecodeSample(kWireIndex<core::Keyframe>, bytes);
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoded.status().message(), "string without its closing NUL");
}

// Cyclone refuses a string over its IDL bound while decoding.
TEST(CycloneDdsSampleCodec, AnIdOverItsBoundIsUndecodable) {
  std::string bytes = cyclonedds::EncodeSample(MakeKeyframe(42, 0));
  // Header (4), map id length (4, little-endian: 8), "floor-3" and its NUL; then a 65-byte id.
  ASSERT_EQ(bytes[4], 8);
  bytes = bytes.substr(0, 4) + std::string("\x42\0\0\0", 4) + std::string(65, 'm') + std::string(1, '\0') +
          bytes.substr(16);
  auto decoded = cyclonedds::DecodeSample(kWireIndex<core::Keyframe>, bytes);
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoded.status().message(), "malformed CDR");
}

TEST(CycloneDdsSampleCodec, AnEncapsulationOtherThanPlainCdrIsUndecodable) {
  std::string bytes = cyclonedds::EncodeSample(MakeKeyframe(42, 0));
  bytes[1] = 0x03;  // PL_CDR_LE: parameter lists, not what a @final type is sent as
  auto decoded = cyclonedds::DecodeSample(kWireIndex<core::Keyframe>, bytes);
  ASSERT_FALSE(decoded.ok());
  EXPECT_EQ(decoded.status().message(), "not plain CDR");
}

}  // namespace
}  // namespace placegraph::transport::testing
