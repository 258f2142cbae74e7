// Test support: reads the tet meshes of ../shared/data/models (VTK XML UnstructuredGrid with
// appended base64 data, zlib-compressed blocks, UInt32 headers, Float64 points and Int64
// connectivity of tetrahedra) without VTK, so Core tests can use them. Includes the small
// DEFLATE decoder (RFC 1950/1951) the compressed blocks need. Throws std::runtime_error.
#pragma once

#include "mesh/TetMesh.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pillow
{
namespace test
{

class Inflater
{
public:
  /// Decompresses one zlib stream (2-byte header, DEFLATE blocks, checksum ignored).
  static std::vector<std::uint8_t> zlib(const std::uint8_t* data, size_t size)
  {
    Inflater in(data, size);
    in.bits(16);
    std::vector<std::uint8_t> out;
    for (bool last = false; !last;)
    {
      last = in.bits(1);
      const int type = in.bits(2);
      if (type == 0)
        in.stored(out);
      else if (type == 1)
        in.fixedBlock(out);
      else if (type == 2)
        in.dynamicBlock(out);
      else
        throw std::runtime_error("inflate: bad block type");
    }
    return out;
  }

private:
  struct Huffman
  {
    std::array<int, 16> count{};
    std::vector<int> symbol;
  };

  Inflater(const std::uint8_t* data, size_t size) : data_(data), size_(size) {}

  int bit()
  {
    if (bitCount_ == 0)
    {
      if (pos_ >= size_)
        throw std::runtime_error("inflate: input ends early");
      bitBuffer_ = data_[pos_++];
      bitCount_ = 8;
    }
    const int b = bitBuffer_ & 1;
    bitBuffer_ >>= 1;
    --bitCount_;
    return b;
  }

  int bits(int n)
  {
    int v = 0;
    for (int i = 0; i < n; ++i)
      v |= bit() << i;
    return v;
  }

  static Huffman build(const int* lengths, int n)
  {
    Huffman h;
    for (int i = 0; i < n; ++i)
      ++h.count[lengths[i]];
    h.count[0] = 0;
    std::array<int, 16> offset{};
    for (int len = 1; len < 15; ++len)
      offset[len + 1] = offset[len] + h.count[len];
    h.symbol.assign(n, 0);
    for (int i = 0; i < n; ++i)
      if (lengths[i])
        h.symbol[offset[lengths[i]]++] = i;
    return h;
  }

  // Canonical codes are read most significant bit first.
  int decode(const Huffman& h)
  {
    int code = 0, first = 0, index = 0;
    for (int len = 1; len < 16; ++len)
    {
      code |= bit();
      const int count = h.count[len];
      if (code - count < first)
        return h.symbol[index + (code - first)];
      index += count;
      first = (first + count) << 1;
      code <<= 1;
    }
    throw std::runtime_error("inflate: bad code");
  }

  void stored(std::vector<std::uint8_t>& out)
  {
    bitCount_ = 0;
    if (pos_ + 4 > size_)
      throw std::runtime_error("inflate: input ends early");
    const size_t len = data_[pos_] | (data_[pos_ + 1] << 8);
    pos_ += 4;
    if (pos_ + len > size_)
      throw std::runtime_error("inflate: input ends early");
    out.insert(out.end(), data_ + pos_, data_ + pos_ + len);
    pos_ += len;
  }

  void codes(std::vector<std::uint8_t>& out, const Huffman& lit, const Huffman& dist)
  {
    static const int lbase[29] = { 3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59,
      67, 83, 99, 115, 131, 163, 195, 227, 258 };
    static const int lext[29] = { 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5,
      5, 5, 0 };
    static const int dbase[30] = { 1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513,
      769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577 };
    static const int dext[30] = { 0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10,
      11, 11, 12, 12, 13, 13 };
    for (;;)
    {
      const int sym = decode(lit);
      if (sym < 256)
        out.push_back(static_cast<std::uint8_t>(sym));
      else if (sym == 256)
        return;
      else
      {
        if (sym - 257 >= 29)
          throw std::runtime_error("inflate: bad length");
        const int len = lbase[sym - 257] + bits(lext[sym - 257]);
        const int ds = decode(dist);
        if (ds >= 30)
          throw std::runtime_error("inflate: bad distance");
        const size_t d = static_cast<size_t>(dbase[ds] + bits(dext[ds]));
        if (d > out.size())
          throw std::runtime_error("inflate: distance too far back");
        for (int i = 0; i < len; ++i)
          out.push_back(out[out.size() - d]);
      }
    }
  }

  void fixedBlock(std::vector<std::uint8_t>& out)
  {
    int lengths[288];
    for (int i = 0; i < 288; ++i)
      lengths[i] = i < 144 ? 8 : (i < 256 ? 9 : (i < 280 ? 7 : 8));
    int dl[30];
    for (int& l : dl)
      l = 5;
    codes(out, build(lengths, 288), build(dl, 30));
  }

  void dynamicBlock(std::vector<std::uint8_t>& out)
  {
    static const int order[19] = { 16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15 };
    const int nlen = bits(5) + 257, ndist = bits(5) + 1, ncode = bits(4) + 4;
    int lengths[320] = {};
    for (int i = 0; i < ncode; ++i)
      lengths[order[i]] = bits(3);
    const Huffman lencode = build(lengths, 19);
    for (int i = 0; i < nlen + ndist;)
    {
      const int sym = decode(lencode);
      if (sym < 16)
      {
        lengths[i++] = sym;
        continue;
      }
      int value = 0, repeat;
      if (sym == 16)
      {
        if (i == 0)
          throw std::runtime_error("inflate: repeat without a length");
        value = lengths[i - 1];
        repeat = 3 + bits(2);
      }
      else
        repeat = sym == 17 ? 3 + bits(3) : 11 + bits(7);
      if (i + repeat > nlen + ndist)
        throw std::runtime_error("inflate: too many lengths");
      while (repeat--)
        lengths[i++] = value;
    }
    codes(out, build(lengths, nlen), build(lengths + nlen, ndist));
  }

  const std::uint8_t* data_;
  size_t size_, pos_ = 0;
  int bitBuffer_ = 0, bitCount_ = 0;
};

inline std::vector<std::uint8_t> base64(const std::string& text, size_t begin, size_t chars)
{
  std::vector<std::uint8_t> out;
  unsigned buffer = 0;
  int have = 0;
  for (size_t i = begin; i < begin + chars && i < text.size(); ++i)
  {
    const char c = text[i];
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else
      continue; // '=' padding
    buffer = (buffer << 6) | static_cast<unsigned>(v);
    have += 6;
    if (have >= 8)
    {
      have -= 8;
      out.push_back(static_cast<std::uint8_t>((buffer >> have) & 0xff));
    }
  }
  return out;
}

/// The bytes of the appended, compressed array starting at character `offset` after '_'.
inline std::vector<std::uint8_t> appendedArray(const std::string& text, size_t start, size_t offset)
{
  const size_t at = start + offset;
  const std::vector<std::uint8_t> first = base64(text, at, 8);
  std::uint32_t blocks;
  std::memcpy(&blocks, first.data(), 4);
  const size_t headerBytes = 4 * (3 + static_cast<size_t>(blocks));
  const size_t headerChars = 4 * ((headerBytes + 2) / 3);
  const std::vector<std::uint8_t> header = base64(text, at, headerChars);
  std::vector<std::uint32_t> h(3 + blocks);
  std::memcpy(h.data(), header.data(), headerBytes);
  size_t compressed = 0;
  for (std::uint32_t b = 0; b < blocks; ++b)
    compressed += h[3 + b];
  const std::vector<std::uint8_t> data = base64(text, at + headerChars, 4 * ((compressed + 2) / 3));
  std::vector<std::uint8_t> out;
  size_t pos = 0;
  for (std::uint32_t b = 0; b < blocks; ++b)
  {
    const std::vector<std::uint8_t> block = Inflater::zlib(data.data() + pos, h[3 + b]);
    out.insert(out.end(), block.begin(), block.end());
    pos += h[3 + b];
  }
  return out;
}

/// The tetrahedra of a model .vtu (every cell must be a tetrahedron).
inline TetMesh readModelVtu(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto attribute = [&](size_t from, const std::string& key) {
    const size_t k = text.find(key + "=\"", from);
    if (k == std::string::npos)
      throw std::runtime_error(path + ": no " + key);
    const size_t b = k + key.size() + 2;
    return text.substr(b, text.find('"', b) - b);
  };
  const auto arrayOffset = [&](const std::string& name) {
    const size_t k = text.find("Name=\"" + name + "\"");
    if (k == std::string::npos)
      throw std::runtime_error(path + ": no array " + name);
    return static_cast<size_t>(std::stoul(attribute(k, "offset")));
  };
  const size_t piece = text.find("<Piece");
  const long nv = std::stol(attribute(piece, "NumberOfPoints"));
  const long nc = std::stol(attribute(piece, "NumberOfCells"));
  const size_t start = text.find('_', text.find("<AppendedData")) + 1;
  const std::vector<std::uint8_t> points = appendedArray(text, start, arrayOffset("Points"));
  const std::vector<std::uint8_t> conn = appendedArray(text, start, arrayOffset("connectivity"));
  if (points.size() != static_cast<size_t>(24 * nv) || conn.size() != static_cast<size_t>(32 * nc))
    throw std::runtime_error(path + ": unexpected array sizes (not a tetrahedral mesh?)");
  TetMesh m;
  m.vertices.resize(nv, 3);
  for (long i = 0; i < 3 * nv; ++i)
    std::memcpy(&m.vertices(i / 3, i % 3), points.data() + 8 * i, 8);
  m.tets.resize(nc, 4);
  for (long i = 0; i < 4 * nc; ++i)
  {
    std::int64_t v;
    std::memcpy(&v, conn.data() + 8 * i, 8);
    m.tets(i / 4, i % 4) = static_cast<int>(v);
  }
  return m;
}

} // namespace test
} // namespace pillow
