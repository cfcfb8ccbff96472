#include "io/gltf_bytes.h"

#include "io/base64_encode.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace {

using io::detail::component_bytes;
using io::detail::decode_base64;
using io::detail::decode_component;
using io::detail::percent_decode;
using io::detail::read_regular_file;
using io::detail::read_u32le;
using io::detail::split_glb;
using io::detail::type_components;
using Bytes = std::vector<uint8_t>;

Bytes bytes_of(const std::string& s) {
  return Bytes(s.begin(), s.end());
}

// decode_base64 on a whole string; the decoded bytes go to *out.
bool base64(const std::string& s, Bytes* out) {
  return decode_base64(s.data(), s.size(), out);
}

std::string encode_base64(const Bytes& b, bool pad) {
  return test_base64::encode(b, pad);
}

TEST(GltfBytesBase64, Rfc4648Vectors) {
  const std::pair<const char*, const char*> vectors[] = {
      {"", ""},
      {"Zg==", "f"},
      {"Zm8=", "fo"},
      {"Zm9v", "foo"},
      {"Zm9vYg==", "foob"},
      {"Zm9vYmE=", "fooba"},
      {"Zm9vYmFy", "foobar"},
  };
  for (const auto& [encoded, decoded] : vectors) {
    SCOPED_TRACE(encoded);
    Bytes out = {1, 2, 3};  // cleared first
    ASSERT_TRUE(base64(encoded, &out));
    EXPECT_EQ(out, bytes_of(decoded));
  }
}

TEST(GltfBytesBase64, PaddingIsOptional) {
  Bytes out;
  ASSERT_TRUE(base64("Zg", &out));
  EXPECT_EQ(out, bytes_of("f"));
  ASSERT_TRUE(base64("Zm8", &out));
  EXPECT_EQ(out, bytes_of("fo"));
  ASSERT_TRUE(base64("Zm9vYg", &out));
  EXPECT_EQ(out, bytes_of("foob"));
}

TEST(GltfBytesBase64, EveryByteAndLengthRoundTrips) {
  Bytes all(256);
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<uint8_t>(i);
  for (size_t size = 0; size <= all.size(); size += size < 16 ? 1 : 61) {
    const Bytes b(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(size));
    for (const bool pad : {true, false}) {
      SCOPED_TRACE(std::to_string(size) + (pad ? " padded" : " unpadded"));
      Bytes out;
      ASSERT_TRUE(base64(encode_base64(b, pad), &out));
      EXPECT_EQ(out, b);
    }
  }
  Bytes out;  // the two digits past 'z' and '9'
  ASSERT_TRUE(base64("+/+/", &out));
  EXPECT_EQ(out, (Bytes{0xFB, 0xFF, 0xBF}));
}

TEST(GltfBytesBase64, UnusedLowBitsAreIgnored) {
  Bytes out;
  ASSERT_TRUE(base64("Zh==", &out));  // "Zg==" with a stray low bit
  EXPECT_EQ(out, bytes_of("f"));
}

TEST(GltfBytesBase64, WrongPaddingIsRejected) {
  Bytes out;
  for (const char* s : {"Zg=", "Zg===", "Zm8==", "Zm9v=", "=", "==", "====", "Z", "Z===", "Zm9vY", "Zg==Zg=="}) {
    SCOPED_TRACE(s);
    EXPECT_FALSE(base64(s, &out));
  }
}

TEST(GltfBytesBase64, InvalidCharactersAreRejected) {
  Bytes out;
  for (const char* s : {"Zm9v\n", "Zm 9v", " Zm9v", "Zm9v-_", "Zm9v.", "Zg=a", "Zm9\t", "Zm9v\xC3\xA9"}) {
    SCOPED_TRACE(s);
    EXPECT_FALSE(base64(s, &out));
  }
  const char with_nul[] = {'Z', 'm', '\0', 'v'};
  EXPECT_FALSE(decode_base64(with_nul, sizeof with_nul, &out));
  EXPECT_TRUE(decode_base64("Zm9vXXXX", 4, &out)) << "only the first n characters count";
  EXPECT_EQ(out, bytes_of("foo"));
}

TEST(GltfBytesPercent, EscapesAreDecodedOnce) {
  std::string out = "stale";
  ASSERT_TRUE(percent_decode("", &out));
  EXPECT_EQ(out, "");
  ASSERT_TRUE(percent_decode("plain/name.bin", &out));
  EXPECT_EQ(out, "plain/name.bin");
  ASSERT_TRUE(percent_decode("a%20b", &out));
  EXPECT_EQ(out, "a b");
  ASSERT_TRUE(percent_decode("%41%62%7a%7A", &out));
  EXPECT_EQ(out, "Abzz");
  ASSERT_TRUE(percent_decode("caf%c3%A9.bin", &out));
  EXPECT_EQ(out, "caf\xC3\xA9.bin");
  ASSERT_TRUE(percent_decode("%2541", &out));
  EXPECT_EQ(out, "%41");
  ASSERT_TRUE(percent_decode("a+b", &out));
  EXPECT_EQ(out, "a+b");
  ASSERT_TRUE(percent_decode("%01%ff", &out));
  EXPECT_EQ(out, "\x01\xFF");
}

TEST(GltfBytesPercent, BrokenEscapesAndNulAreRejected) {
  std::string out;
  for (const char* s : {"%", "%4", "ab%", "ab%2", "%zz", "%g0", "%0g", "% 20", "%-1", "%00", "a%00b"}) {
    SCOPED_TRACE(s);
    EXPECT_FALSE(percent_decode(s, &out));
  }
}

TEST(GltfBytesComponents, LittleEndianAndSizes) {
  const uint8_t b[] = {0x78, 0x56, 0x34, 0x12, 0xFF};
  EXPECT_EQ(read_u32le(b), 0x12345678u);
  EXPECT_EQ(read_u32le(b + 1), 0xFF123456u);
  EXPECT_EQ(component_bytes(io::detail::kByte), 1u);
  EXPECT_EQ(component_bytes(io::detail::kUnsignedByte), 1u);
  EXPECT_EQ(component_bytes(io::detail::kShort), 2u);
  EXPECT_EQ(component_bytes(io::detail::kUnsignedShort), 2u);
  EXPECT_EQ(component_bytes(io::detail::kUnsignedInt), 4u);
  EXPECT_EQ(component_bytes(io::detail::kFloat), 4u);
  EXPECT_EQ(component_bytes(5124), 0u);  // INT is no accessor componentType
  EXPECT_EQ(component_bytes(0), 0u);
  EXPECT_EQ(type_components("SCALAR"), 1u);
  EXPECT_EQ(type_components("VEC2"), 2u);
  EXPECT_EQ(type_components("VEC3"), 3u);
  EXPECT_EQ(type_components("VEC4"), 4u);
  EXPECT_EQ(type_components("MAT2"), 4u);
  EXPECT_EQ(type_components("MAT3"), 9u);
  EXPECT_EQ(type_components("MAT4"), 16u);
  EXPECT_EQ(type_components("vec3"), 0u);
  EXPECT_EQ(type_components(""), 0u);
}

TEST(GltfBytesComponents, NormalizedDecoding) {
  const float f = -2.5f;
  uint8_t fb[4];
  std::memcpy(fb, &f, sizeof f);  // little-endian hosts only, as glTF readers everywhere assume
  EXPECT_EQ(decode_component(fb, io::detail::kFloat), -2.5f);
  const uint8_t nan[] = {0x00, 0x00, 0xC0, 0x7F};
  EXPECT_TRUE(std::isnan(decode_component(nan, io::detail::kFloat)));

  const uint8_t b127[] = {0x7F}, b128[] = {0x80}, b129[] = {0x81}, b0[] = {0x00}, b255[] = {0xFF};
  EXPECT_EQ(decode_component(b127, io::detail::kByte), 1.0f);
  EXPECT_EQ(decode_component(b128, io::detail::kByte), -1.0f);  // -128 / 127 clamps to -1
  EXPECT_EQ(decode_component(b129, io::detail::kByte), -1.0f);
  EXPECT_EQ(decode_component(b0, io::detail::kByte), 0.0f);
  EXPECT_EQ(decode_component(b255, io::detail::kUnsignedByte), 1.0f);
  EXPECT_EQ(decode_component(b0, io::detail::kUnsignedByte), 0.0f);

  const uint8_t s_max[] = {0xFF, 0x7F}, s_min[] = {0x00, 0x80}, s_half[] = {0x00, 0x40}, u_max[] = {0xFF, 0xFF};
  EXPECT_EQ(decode_component(s_max, io::detail::kShort), 1.0f);
  EXPECT_EQ(decode_component(s_min, io::detail::kShort), -1.0f);
  EXPECT_FLOAT_EQ(decode_component(s_half, io::detail::kShort), 16384.0f / 32767.0f);
  EXPECT_EQ(decode_component(u_max, io::detail::kUnsignedShort), 1.0f);
  EXPECT_EQ(decode_component(u_max, io::detail::kUnsignedInt), 0.0f);
  EXPECT_EQ(decode_component(u_max, 0), 0.0f);
}

struct Chunk {
  uint32_t type;
  std::string data;
};

constexpr uint32_t kJson = 0x4E4F534Au, kBin = 0x004E4942u;

void put_u32(std::string* s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s->push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

// A .glb: the 12-byte header (magic, version, `length`, or the real size when `length` is 0) and
// the chunks as given, each an 8-byte header and its bytes.
std::string glb(const std::vector<Chunk>& chunks, uint32_t version = 2, uint32_t length = 0) {
  std::string body;
  for (const Chunk& c : chunks) {
    put_u32(&body, static_cast<uint32_t>(c.data.size()));
    put_u32(&body, c.type);
    body += c.data;
  }
  std::string s;
  put_u32(&s, io::detail::kGlbMagic);
  put_u32(&s, version);
  put_u32(&s, length ? length : static_cast<uint32_t>(12 + body.size()));
  return s + body;
}

struct Split {
  bool ok = false;
  std::string json, error;
  Bytes bin;
  bool has_bin = false;
};

Split split(const std::string& file) {
  const Bytes b = bytes_of(file);
  Split r;
  size_t begin = 0, size = 0;
  r.ok = split_glb(b, &begin, &size, &r.bin, &r.has_bin, &r.error);
  if (r.ok) {
    EXPECT_LE(begin + size, b.size());
    r.json = file.substr(begin, size);
  }
  return r;
}

TEST(GltfBytesGlb, JsonAndBinChunks) {
  const std::string json = R"({"asset":{"version":"2.0"}})";
  const std::string bin("\x01\x00\x02\xFF", 4);
  const Split r = split(glb({{kJson, json}, {kBin, bin}}));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.json, json);
  EXPECT_TRUE(r.has_bin);
  EXPECT_EQ(r.bin, bytes_of(bin));

  const std::string magic_only = glb({{kJson, json}});
  EXPECT_EQ(read_u32le(reinterpret_cast<const uint8_t*>(magic_only.data())), io::detail::kGlbMagic);
  EXPECT_EQ(magic_only.compare(0, 4, "glTF"), 0);
  const Split no_bin = split(magic_only);
  ASSERT_TRUE(no_bin.ok) << no_bin.error;
  EXPECT_EQ(no_bin.json, json);
  EXPECT_FALSE(no_bin.has_bin);

  const Split empty_json = split(glb({{kJson, ""}}));  // 20 bytes: the smallest accepted
  ASSERT_TRUE(empty_json.ok) << empty_json.error;
  EXPECT_EQ(empty_json.json, "");
}

TEST(GltfBytesGlb, OnlyTheFirstBinChunkCountsAndOthersAreSkipped) {
  const Split r = split(glb({{kJson, "{}"}, {0x12345678u, "skip"}, {kBin, "first"}, {kBin, "second"}}));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.json, "{}");
  EXPECT_TRUE(r.has_bin);
  EXPECT_EQ(r.bin, bytes_of("first"));
}

TEST(GltfBytesGlb, BytesPastTheHeadersLengthAreIgnored) {
  const std::string json_only = glb({{kJson, "{}"}});
  const std::string file = glb({{kJson, "{}"}, {kBin, "bin"}}, 2, static_cast<uint32_t>(json_only.size()));
  const Split r = split(file);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.json, "{}");
  EXPECT_FALSE(r.has_bin);
}

TEST(GltfBytesGlb, TooShortOrWrongVersion) {
  const std::string good = glb({{kJson, "{}"}, {kBin, "bin"}});
  for (size_t size = 0; size < 20; ++size) {
    SCOPED_TRACE(size);
    const Split r = split(good.substr(0, size));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("too short"), std::string::npos) << r.error;
  }
  for (const uint32_t version : {0u, 1u, 3u, 0xFFFFFFFFu}) {
    SCOPED_TRACE(version);
    const Split r = split(glb({{kJson, "{}"}}, version));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("version"), std::string::npos) << r.error;
  }
}

TEST(GltfBytesGlb, TruncatedFilesFail) {
  const std::string good = glb({{kJson, R"({"asset":{"version":"2.0"}})"}, {kBin, std::string(40, '\x7F')}});
  ASSERT_TRUE(split(good).ok);
  for (size_t size = 20; size < good.size(); ++size) {
    SCOPED_TRACE(size);
    const Split r = split(good.substr(0, size));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("truncated"), std::string::npos) << r.error;
  }
}

TEST(GltfBytesGlb, LyingHeadersFail) {
  const std::string json = "{}";
  {  // a chunk length past the end, up to the largest uint32_t (no overflow)
    for (const uint32_t claim : {3u, 100u, 0x7FFFFFFFu, 0xFFFFFFF8u, 0xFFFFFFFFu}) {
      SCOPED_TRACE(claim);
      std::string file = glb({{kJson, json}});
      std::string le;
      put_u32(&le, claim);
      file.replace(12, 4, le);
      const Split r = split(file);
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.error.find("claims"), std::string::npos) << r.error;
    }
  }
  {  // a BIN chunk that claims more than is left
    std::string file = glb({{kJson, json}, {kBin, "bin"}});
    std::string le;
    put_u32(&le, 4);
    file.replace(12 + 8 + json.size(), 4, le);
    const Split r = split(file);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("claims"), std::string::npos) << r.error;
  }
  {  // the header's length ends inside the second chunk's header
    const std::string file = glb({{kJson, json}, {kBin, "bin"}}, 2, static_cast<uint32_t>(12 + 8 + json.size() + 4));
    const Split r = split(file);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("inside a chunk header"), std::string::npos) << r.error;
  }
  {  // the header's length leaves no room for any chunk
    for (const uint32_t length : {1u, 12u}) {
      SCOPED_TRACE(length);
      const Split r = split(glb({{kJson, json}}, 2, length));
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.error.find("no JSON chunk"), std::string::npos) << r.error;
    }
  }
  {  // the first chunk is BIN
    const Split r = split(glb({{kBin, "bin"}, {kJson, json}}));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("first chunk is not JSON"), std::string::npos) << r.error;
  }
}

// A fresh file path for this test.
std::string temp_path(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + "rigscope_gltf_bytes_" + info->name() + "_" + name;
}

std::string write_temp(const std::string& name, const std::string& bytes) {
  const std::string path = temp_path(name);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  EXPECT_TRUE(f.good()) << "cannot write " << path;
  return path;
}

TEST(GltfBytesFile, ReadsUpToTheCapAndTellsWhetherMoreFollows) {
  const std::string data(200000, 'x');  // more than one 64 KiB read
  const std::string path = write_temp("data.bin", data);
  struct Case {
    uint64_t cap;
    size_t size;
    bool more;
  };
  const Case cases[] = {{0, 0, true},
                        {1, 1, true},
                        {70000, 70000, true},
                        {199999, 199999, true},
                        {200000, 200000, false},
                        {200001, 200000, false},
                        {std::numeric_limits<uint64_t>::max(), 200000, false}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.cap);
    Bytes out = {9};
    bool more = !c.more;
    std::string why;
    ASSERT_TRUE(read_regular_file(path, c.cap, &out, &more, &why)) << why;
    EXPECT_EQ(out.size(), c.size);
    EXPECT_EQ(more, c.more);
    EXPECT_EQ(out, Bytes(c.size, 'x'));
  }
  const std::string empty = write_temp("empty.bin", "");
  Bytes out = {9};
  bool more = true;
  std::string why;
  ASSERT_TRUE(read_regular_file(empty, 0, &out, &more, &why)) << why;
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(more);
}

TEST(GltfBytesFile, MissingFilesFoldersAndDevicesAreRefused) {
  Bytes out;
  bool more = false;
  std::string why;
  EXPECT_FALSE(read_regular_file(temp_path("absent.bin"), 100, &out, &more, &why));
  EXPECT_NE(why.find("no such file"), std::string::npos) << why;
  const std::string folder = temp_path("folder");
  std::filesystem::create_directories(folder);
  EXPECT_FALSE(read_regular_file(folder, 100, &out, &more, &why));
  EXPECT_NE(why.find("not a regular file"), std::string::npos) << why;
  EXPECT_FALSE(read_regular_file("/dev/zero", 100, &out, &more, &why));  // would never end
  EXPECT_NE(why.find("not a regular file"), std::string::npos) << why;
  EXPECT_FALSE(read_regular_file("", 100, &out, &more, &why));
  EXPECT_NE(why.find("no such file"), std::string::npos) << why;
}

}  // namespace
