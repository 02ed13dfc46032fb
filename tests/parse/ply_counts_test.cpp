// check_ply_counts: PLY files written here from a mesh (ascii, binary little and big
// endian) pass; every truncation of the body, any byte or token past the last element, a
// face index outside the vertex count and a count larger than the file are refused.
#include "readers/parse/ply_counts.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>

#include "core/mesh/procedural_meshes.h"

namespace shellmaps {
namespace {

enum class Encoding { Ascii, Little, Big };

// `bytes` bytes of `value` in the file's byte order.
void put(std::string& out, uint64_t value, int bytes, Encoding e) {
  for (int k = 0; k < bytes; ++k) {
    const int shift = 8 * (e == Encoding::Little ? k : bytes - 1 - k);
    out.push_back(static_cast<char>((value >> shift) & 0xff));
  }
}

std::string header(Encoding e, int nv, int nf, const char* index_type) {
  std::ostringstream h;
  h << "ply\nformat "
    << (e == Encoding::Ascii ? "ascii" : e == Encoding::Little ? "binary_little_endian" : "binary_big_endian")
    << " 1.0\ncomment written by ply_counts_test\nelement vertex " << nv
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << nf
    << "\nproperty list uchar " << index_type << " vertex_indices\nend_header\n";
  return h.str();
}

// The mesh as PLY with 4-byte face indices; the body starts at header(...).size().
std::string ply(const TriMesh& m, Encoding e, const char* index_type = "int") {
  std::string out = header(e, m.num_vertices(), m.num_faces(), index_type);
  std::ostringstream text;
  text.precision(17);
  for (int v = 0; v < m.num_vertices(); ++v)
    for (int c = 0; c < 3; ++c) {
      if (e == Encoding::Ascii) {
        text << m.V(v, c) << (c == 2 ? "\n" : " ");
      } else {
        uint64_t bits = 0;
        const double x = m.V(v, c);
        static_assert(sizeof(bits) == sizeof(x), "IEEE double");
        std::memcpy(&bits, &x, sizeof(x));
        put(out, bits, 8, e);
      }
    }
  for (int f = 0; f < m.num_faces(); ++f) {
    if (e == Encoding::Ascii) text << 3;
    else put(out, 3, 1, e);
    for (int c = 0; c < 3; ++c) {
      if (e == Encoding::Ascii) text << ' ' << m.F(f, c);
      else put(out, static_cast<uint32_t>(m.F(f, c)), 4, e);
    }
    if (e == Encoding::Ascii) text << '\n';
  }
  return out + text.str();
}

const TriMesh& sphere() {
  static const TriMesh m = make_icosphere(1);
  return m;
}

TEST(ply_counts, AcceptsWhatAHeaderSaysInEveryEncoding) {
  for (Encoding e : {Encoding::Ascii, Encoding::Little, Encoding::Big}) {
    const Status s = check_ply_counts(ply(sphere(), e));
    EXPECT_TRUE(s.ok()) << static_cast<int>(e) << ": " << s.message;
  }
  EXPECT_TRUE(check_ply_counts(ply(sphere(), Encoding::Little, "uint")).ok());
}

TEST(ply_counts, RefusesEveryTruncationOfABinaryBody) {
  for (Encoding e : {Encoding::Little, Encoding::Big}) {
    const std::string full = ply(sphere(), e);
    const size_t body = header(e, sphere().num_vertices(), sphere().num_faces(), "int").size();
    ASSERT_EQ(full.size() - body, 42u * 24 + 80u * 13);  // 3 doubles per vertex, uchar + 3 ints per face
    for (size_t cut = body; cut < full.size(); ++cut) {
      const Status s = check_ply_counts(full.substr(0, cut));
      ASSERT_FALSE(s.ok()) << "cut at " << cut;
      EXPECT_NE(s.message.find("shorter than its header says"), std::string::npos) << s.message;
    }
  }
}

TEST(ply_counts, RefusesAMissingTokenAndDataAfterTheLastElement) {
  const std::string ascii = ply(sphere(), Encoding::Ascii);
  const Status short_body = check_ply_counts(ascii.substr(0, ascii.find_last_of(' ')));  // last index gone
  ASSERT_FALSE(short_body.ok());
  EXPECT_NE(short_body.message.find("shorter"), std::string::npos) << short_body.message;
  EXPECT_TRUE(check_ply_counts(ascii + "\n\n  ").ok());  // whitespace is no data
  const Status extra_token = check_ply_counts(ascii + "0\n");
  ASSERT_FALSE(extra_token.ok());
  EXPECT_NE(extra_token.message.find("42 vertices and 80 faces"), std::string::npos) << extra_token.message;
  for (Encoding e : {Encoding::Little, Encoding::Big}) {
    const Status extra_byte = check_ply_counts(ply(sphere(), e) + '\0');
    ASSERT_FALSE(extra_byte.ok());
    EXPECT_NE(extra_byte.message.find("1 bytes after the last element"), std::string::npos) << extra_byte.message;
  }
}

TEST(ply_counts, NamesTheFaceWithAnIndexOutsideTheVertices) {
  const int nv = sphere().num_vertices();
  for (int bad : {nv, -1}) {
    TriMesh m = sphere();
    m.F(57, 2) = bad;
    for (Encoding e : {Encoding::Ascii, Encoding::Little, Encoding::Big}) {
      const Status s = check_ply_counts(ply(m, e));
      ASSERT_FALSE(s.ok()) << bad;
      EXPECT_EQ(s.face, 57) << s.message;
      EXPECT_NE(s.message.find("face 57: index " + std::to_string(bad) + " out of range"), std::string::npos)
          << s.message;
    }
  }
  // Read as unsigned, the same bytes are 2^32 - 1: still out of range, never negative.
  TriMesh m = sphere();
  m.F(3, 0) = -1;
  const Status s = check_ply_counts(ply(m, Encoding::Little, "uint"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("face 3: index 4294967295"), std::string::npos) << s.message;
}

TEST(ply_counts, RefusesACountTheFileCannotHoldAndABadHeader) {
  std::string big = ply(sphere(), Encoding::Little);
  const std::string count = "element face 80\n";
  big.replace(big.find(count), count.size(), "element face 4000000000\n");
  const Status s = check_ply_counts(big);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("4000000000 face elements, more than the"), std::string::npos) << s.message;
  EXPECT_FALSE(check_ply_counts("").ok());
  EXPECT_FALSE(check_ply_counts("ply\nformat ascii 1.0\nelement vertex 0\n").ok());  // no end_header
  const Status format = check_ply_counts("ply\nformat binary_middle_endian 1.0\nend_header\n");
  ASSERT_FALSE(format.ok());
  EXPECT_NE(format.message.find("unknown PLY format 'binary_middle_endian'"), std::string::npos) << format.message;
  const Status type = check_ply_counts("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n1\n");
  ASSERT_FALSE(type.ok());
  EXPECT_NE(type.message.find("unknown type 'quad'"), std::string::npos) << type.message;
}

}  // namespace
}  // namespace shellmaps
