#include "readers/parse/vtk_xml_binary.h"

#include "readers/parse/xml_attribute.h"

#include <lz4.h>
#include <lzma.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace shellmaps {
namespace {


Status fail(const std::string& what) { return Status::Error(StatusCode::InvalidMesh, what); }


// Bytes from raw data or from base64 text, decoded one 4-character quantum at a time; a padded
// quantum ends one base64 segment and the next begins after it (how vtkXMLWriter writes a
// compressed array's header and its blocks).
class ByteSource {
 public:
  ByteSource(std::string_view data, bool base64) : data_(data), base64_(base64) {}

  // An upper bound of the bytes left.
  uint64_t remaining() const {
    return base64_ ? (data_.size() - pos_) / 4 * 3 + 3 + pending_size_ - taken_ : data_.size() - pos_;
  }

  // Reads up to n bytes; returns how many there were.
  size_t read_some(uint8_t* out, size_t n) {
    if (!base64_) {
      const size_t k = std::min(n, data_.size() - pos_);
      if (k > 0) std::memcpy(out, data_.data() + pos_, k);
      pos_ += k;
      return k;
    }
    size_t i = 0;
    for (; i < n; ++i) {
      if (taken_ == pending_size_ && !decode_quantum()) break;
      out[i] = pending_[taken_++];
    }
    return i;
  }

  bool read(uint8_t* out, size_t n) { return read_some(out, n) == n; }

 private:
  bool decode_quantum() {
    pending_size_ = 0;
    taken_ = 0;
    int digits[4];
    int k = 0;
    while (k < 4 && pos_ < data_.size()) {
      const char c = data_[pos_++];
      const int d = kDigits[static_cast<unsigned char>(c)];
      if (d >= 0) {
        digits[k++] = d;
      } else if (c == '=') {
        digits[k++] = -2;
      } else if (!std::isspace(static_cast<unsigned char>(c))) {
        return false;  // VTK's decoder stops there too: the data ends short
      }
    }
    if (k < 4 || digits[0] < 0 || digits[1] < 0) return false;
    pending_[pending_size_++] = static_cast<uint8_t>((digits[0] << 2) | (digits[1] >> 4));
    if (digits[2] >= 0) pending_[pending_size_++] = static_cast<uint8_t>(((digits[1] & 15) << 4) | (digits[2] >> 2));
    if (digits[2] >= 0 && digits[3] >= 0) pending_[pending_size_++] = static_cast<uint8_t>(((digits[2] & 3) << 6) | digits[3]);
    return true;
  }

  static constexpr auto kDigits = [] {
    std::array<int, 256> t{};
    for (int& v : t) v = -1;
    for (int i = 0; i < 26; ++i) t['A' + i] = i, t['a' + i] = 26 + i;
    for (int i = 0; i < 10; ++i) t['0' + i] = 52 + i;
    t['+'] = 62;
    t['/'] = 63;
    return t;
  }();

  std::string_view data_;
  bool base64_;
  size_t pos_ = 0;
  uint8_t pending_[3] = {0, 0, 0};
  size_t pending_size_ = 0;
  size_t taken_ = 0;
};

uint64_t unsigned_word(const uint8_t* b, int size, bool big_endian) {
  uint64_t v = 0;
  for (int i = 0; i < size; ++i) v = (v << 8) | b[big_endian ? i : size - 1 - i];
  return v;
}

int64_t signed_word(const uint8_t* b, int size, bool is_signed, bool big_endian) {
  const uint64_t u = unsigned_word(b, size, big_endian);
  if (!is_signed) return u > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())
                             ? std::numeric_limits<int64_t>::max()
                             : static_cast<int64_t>(u);
  if (size == 8) return static_cast<int64_t>(u);
  const uint64_t sign = uint64_t{1} << (8 * size - 1);
  return static_cast<int64_t>(u ^ sign) - static_cast<int64_t>(sign);
}

bool decompress(const std::string& compressor, const std::vector<uint8_t>& in, std::vector<uint8_t>& out) {
  if (compressor == "vtkZLibDataCompressor") {
    uLongf n = static_cast<uLongf>(out.size());
    return uncompress(out.data(), &n, in.data(), static_cast<uLong>(in.size())) == Z_OK && n == out.size();
  }
  if (compressor == "vtkLZ4DataCompressor") {
    if (in.size() > static_cast<size_t>(std::numeric_limits<int>::max()) ||
        out.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
      return false;
    return LZ4_decompress_safe(reinterpret_cast<const char*>(in.data()), reinterpret_cast<char*>(out.data()),
                               static_cast<int>(in.size()), static_cast<int>(out.size())) ==
           static_cast<int>(out.size());
  }
  if (compressor == "vtkLZMADataCompressor") {
    uint64_t memlimit = uint64_t{1} << 30;
    size_t in_pos = 0, out_pos = 0;
    return lzma_stream_buffer_decode(&memlimit, 0, nullptr, in.data(), &in_pos, in.size(), out.data(), &out_pos,
                                     out.size()) == LZMA_OK &&
           out_pos == out.size();
  }
  return false;
}

// Bytes one compressed block can expand to, at most: zlib stays under ~1:1032, LZ4 under 1:255,
// LZMA (.xz) is bounded here generously; no block of a real file is over 256 MB.
uint64_t block_bound(uint64_t compressed) {
  return std::min<uint64_t>(compressed > (uint64_t{1} << 40) ? uint64_t{1} << 40 : 8192 * compressed + 65536,
                            uint64_t{256} << 20);
}

}  // namespace

VtkXmlEncoding vtk_xml_encoding(std::string_view file) {
  VtkXmlEncoding e;
  const size_t root = file.find("<VTKFile");
  if (root != std::string_view::npos) {
    const size_t close = file.find('>', root);
    const std::string_view tag = file.substr(root, close == std::string_view::npos ? 0 : close - root);
    if (xml_attribute(tag, "header_type") == "UInt64") e.header_bytes = 8;
    e.big_endian = xml_attribute(tag, "byte_order") == "BigEndian";
    e.compressor = std::string(xml_attribute(tag, "compressor"));
  }
  const size_t app = file.find("<AppendedData");
  if (app != std::string_view::npos) {
    const size_t close = file.find('>', app);
    if (close != std::string_view::npos) {
      e.appended_base64 = xml_attribute(file.substr(app, close - app), "encoding") == "base64";
      // As vtkXMLDataParser::FindAppendedDataPosition: past the '>' and any white space, a '_'
      // is skipped; any other first byte is the data's first byte (with a warning).
      size_t at = close + 1;
      while (at < file.size() && std::isspace(static_cast<unsigned char>(file[at]))) ++at;  // VTK's IsSpace
      if (at < file.size() && file[at] == '_') ++at;
      e.appended = file.substr(std::min(at, file.size()));
    }
  }
  return e;
}

Status decode_vtk_xml_binary(std::string_view tag, std::string_view body, const VtkXmlEncoding& encoding,
                             uint64_t& bytes, const std::function<bool(const uint8_t*, size_t)>& chunk,
                             uint64_t* stated) {
  bytes = 0;
  uint64_t stated_here = 0;
  if (!stated) stated = &stated_here;
  *stated = 0;
  std::string_view data = body;
  bool base64 = true;
  const std::string_view format = xml_attribute(tag, "format");
  if (format == "appended") {
    const std::string offset_text(xml_attribute(tag, "offset"));
    char* end = nullptr;
    const unsigned long long offset = std::strtoull(offset_text.c_str(), &end, 10);
    if (offset_text.empty() || *end != '\0') return fail("appended data without an offset");
    if (offset > encoding.appended.size())
      return fail("offset " + offset_text + " is past the " + std::to_string(encoding.appended.size()) +
                  " bytes of appended data");
    data = encoding.appended.substr(offset);
    base64 = encoding.appended_base64;
  } else if (format != "binary") {
    return fail("format '" + std::string(format.substr(0, 32)) + "' is not binary or appended");
  }
  ByteSource in(data, base64);
  const int h = encoding.header_bytes;
  uint8_t word[8];
  auto header = [&](uint64_t& v) {
    if (!in.read(word, static_cast<size_t>(h))) return false;
    v = unsigned_word(word, h, encoding.big_endian);
    return true;
  };
  const auto short_header = [] { return fail("the data is shorter than its header"); };
  std::vector<uint8_t> buffer;

  if (encoding.compressor.empty()) {
    uint64_t declared = 0;
    if (!header(declared)) return short_header();
    *stated = declared;
    declared = std::min(declared, in.remaining());
    buffer.resize(65536);
    while (bytes < declared) {
      const size_t n = static_cast<size_t>(std::min<uint64_t>(buffer.size(), declared - bytes));
      const size_t got = in.read_some(buffer.data(), n);  // the rest of a short stream counts too
      bytes += got;
      if ((got > 0 && !chunk(buffer.data(), got)) || got < n) break;
    }
    return Status::Success();
  }

  uint64_t blocks = 0, block_size = 0, last_size = 0;
  if (!header(blocks) || !header(block_size) || !header(last_size)) return short_header();
  if (blocks > in.remaining() / static_cast<uint64_t>(h)) return short_header();
  // VTK's reader divides by the block size and indexes blocks by offset / block size: a header
  // with no whole block size, or a last block larger than the others, or a last block without
  // blocks, makes it divide by zero or read past its block table.
  if (blocks > 0 && block_size == 0)
    return fail("the compressed header says " + std::to_string(blocks) + (blocks == 1 ? " block" : " blocks") + " of 0 bytes");
  if (last_size > block_size)
    return fail("the compressed header's last block (" + std::to_string(last_size) +
                " bytes) is larger than its block size (" + std::to_string(block_size) + " bytes)");
  if (blocks == 0 && last_size != 0)
    return fail("the compressed header says no blocks but a last block of " + std::to_string(last_size) + " bytes");
  // (the checks above bound the sum: blocks <= the bytes left, each block at most block_size)
  *stated = blocks == 0 ? 0
            : (blocks - 1) * std::min<uint64_t>(block_size, uint64_t{1} << 40) + (last_size ? last_size : block_size);
  std::vector<uint64_t> compressed(blocks);
  for (uint64_t& c : compressed)
    if (!header(c)) return short_header();
  std::vector<uint8_t> packed;
  for (uint64_t b = 0; b < blocks; ++b) {
    const uint64_t raw = b + 1 == blocks && last_size != 0 ? last_size : block_size;
    if (compressed[b] > in.remaining()) return Status::Success();  // short: the caller counts the bytes
    if (raw > block_bound(compressed[b]))
      return fail("block " + std::to_string(b) + " says " + std::to_string(raw) + " bytes, more than its " +
                  std::to_string(compressed[b]) + " compressed bytes can hold");
    packed.resize(compressed[b]);
    if (!in.read(packed.data(), packed.size())) return Status::Success();
    buffer.resize(raw);
    if (!decompress(encoding.compressor, packed, buffer))
      return fail("block " + std::to_string(b) + " does not decompress (" + encoding.compressor + ")");
    bytes += raw;
    if (!chunk(buffer.data(), buffer.size())) break;
  }
  return Status::Success();
}

Status visit_vtk_xml_integers(std::string_view tag, std::string_view body, const VtkXmlEncoding& encoding,
                              uint64_t limit, uint64_t& count,
                              const std::function<bool(uint64_t, int64_t)>& visit) {
  count = 0;
  const std::string_view type = xml_attribute(tag, "type");
  const int size = vtk_xml_word_size(type);
  if (size == 0 || type.substr(0, 5) == "Float")
    return fail("type '" + std::string(type.substr(0, 32)) + "' is not an integer type");
  const bool is_signed = type.substr(0, 1) == "I";

  if (xml_attribute(tag, "format") == "ascii") {
    bool going = true;
    std::string_view word;
    for (size_t i = 0; next_vtk_xml_token(body, i, word);) {
      if (going && count < limit) {
        const std::string token(word.substr(0, 64));
        char* end = nullptr;
        const long long v = std::strtoll(token.c_str(), &end, 10);
        if (end == token.c_str() || *end != '\0')
          return fail("value " + std::to_string(count) + " ('" + token.substr(0, 32) + "') is not an integer");
        going = visit(count, v);
      }
      ++count;
    }
    return Status::Success();
  }

  // Every value is decoded (so `count` is exact), and visited up to `limit` or a refusal.
  std::vector<uint8_t> carry;
  bool going = true;
  uint64_t bytes = 0;
  const Status s = decode_vtk_xml_binary(tag, body, encoding, bytes, [&](const uint8_t* data, size_t n) {
    if (!going || count >= limit) return true;
    carry.insert(carry.end(), data, data + n);
    size_t at = 0;
    for (; at + static_cast<size_t>(size) <= carry.size() && going && count < limit; at += static_cast<size_t>(size))
      going = visit(count++, signed_word(carry.data() + at, size, is_signed, encoding.big_endian));
    carry.erase(carry.begin(), carry.begin() + static_cast<std::ptrdiff_t>(at));
    return true;
  });
  count = bytes / static_cast<uint64_t>(size);
  return s;
}

bool next_vtk_xml_token(std::string_view body, size_t& at, std::string_view& token) {
  while (at < body.size() && std::isspace(static_cast<unsigned char>(body[at]))) ++at;
  size_t end = at;
  while (end < body.size() && !std::isspace(static_cast<unsigned char>(body[end]))) ++end;
  token = body.substr(at, end - at);
  at = end;
  return !token.empty();
}

int vtk_xml_word_size(std::string_view type) {
  for (const auto& [name, bytes] :
       {std::pair<std::string_view, int>{"Int8", 1}, {"UInt8", 1}, {"Int16", 2}, {"UInt16", 2}, {"Int32", 4},
        {"UInt32", 4}, {"Int64", 8}, {"UInt64", 8}, {"Float32", 4}, {"Float64", 8}})
    if (type == name) return bytes;
  return 0;
}

}  // namespace shellmaps
