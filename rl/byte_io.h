// Little-endian byte serialisation with bounds-checked reading, for rl/table_io.cpp.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rl/observation.h"

namespace rl {

/// Little-endian serialisation into a byte string.
struct ByteWriter {
  std::string b;  ///< the bytes written so far
  /// Appends the low `bytes` bytes of v, least significant first.
  void u(uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  /// Appends a 32-bit unsigned integer.
  void u32(uint32_t v) { u(v, 4); }
  /// Appends a 64-bit unsigned integer.
  void u64(uint64_t v) { u(v, 8); }
  /// Appends a 32-bit signed integer (two's complement).
  void i32(int v) { u(static_cast<uint32_t>(v), 4); }
  /// Appends a double bit for bit.
  void f64(double v) { u(std::bit_cast<uint64_t>(v), 8); }
  /// Appends a u32 length and the characters.
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    b += s;
  }
  /// Appends a u32 count and the i32 values.
  void ints(const std::vector<int>& v) {
    u32(static_cast<uint32_t>(v.size()));
    for (int x : v) i32(x);
  }
  /// Appends the discrete part of o: u32 n, n 16-bit values.
  void obs(const Observation& o) {
    u32(static_cast<uint32_t>(o.n));
    for (int i = 0; i < o.n; ++i) u(static_cast<uint16_t>(o.v[static_cast<size_t>(i)]), 2);
  }
  /// Appends n doubles.
  void row(const double* w, int n) {
    for (int a = 0; a < n; ++a) f64(w[a]);
  }
};

/// Bounds-checked reading of b[pos, end); the first failure names the byte offset and field.
struct ByteReader {
  const std::string& b;  ///< the data
  size_t pos = 0;        ///< next byte to read
  size_t end = 0;        ///< one past the last readable byte
  std::string error;     ///< first failure ("byte N: ..."), empty while all is well

  /// Reads `bytes` little-endian bytes into v; false (error set) if they are not there.
  bool take(uint64_t& v, int bytes, const char* what) {
    if (!error.empty()) return false;
    if (end - pos < static_cast<size_t>(bytes)) {
      error = "byte " + std::to_string(pos) + ": " + what + " runs past the end of the data";
      return false;
    }
    v = 0;
    for (int i = 0; i < bytes; ++i)
      v |= static_cast<uint64_t>(static_cast<uint8_t>(b[pos + static_cast<size_t>(i)])) << (8 * i);
    pos += static_cast<size_t>(bytes);
    return true;
  }
  /// Records a failure at the current offset (if none yet) and returns false.
  bool fail(const std::string& what) {
    if (error.empty()) error = "byte " + std::to_string(pos) + ": " + what;
    return false;
  }
  /// Reads a u32 (0 after a failure).
  uint32_t u32(const char* what) {
    uint64_t v = 0;
    take(v, 4, what);
    return static_cast<uint32_t>(v);
  }
  /// Reads a u64 (0 after a failure).
  uint64_t u64(const char* what) {
    uint64_t v = 0;
    take(v, 8, what);
    return v;
  }
  /// Reads an i32.
  int i32(const char* what) { return static_cast<int>(static_cast<int32_t>(u32(what))); }
  /// Reads a double.
  double f64(const char* what) { return std::bit_cast<double>(u64(what)); }
  /// Reads a string written by ByteWriter::str.
  std::string str(const char* what) {
    const uint32_t n = u32(what);
    if (!error.empty()) return {};
    if (end - pos < n) {
      fail(std::string(what) + ": length " + std::to_string(n) + " runs past the end");
      return {};
    }
    std::string s = b.substr(pos, n);
    pos += n;
    return s;
  }
  /// Reads a u64 count of elements of at least minBytes each; fails if they cannot fit.
  uint64_t count(const char* what, size_t minBytes) {
    const uint64_t n = u64(what);
    if (error.empty() && n > (end - pos) / std::max<size_t>(minBytes, 1)) {
      fail(std::string(what) + ": count " + std::to_string(n) + " does not fit in the file");
      return 0;
    }
    return n;
  }
  /// Reads a list written by ByteWriter::ints.
  std::vector<int> ints(const char* what) {
    const uint32_t n = u32(what);
    if (error.empty() && n > (end - pos) / 4) fail(std::string(what) + ": too many entries");
    std::vector<int> v;
    for (uint32_t i = 0; i < n && error.empty(); ++i) v.push_back(i32(what));
    return v;
  }
  /// Reads an observation written by ByteWriter::obs (at most kMaxDims values).
  Observation obs(const char* what) {
    Observation o;
    const uint32_t n = u32(what);
    if (error.empty() && n > static_cast<uint32_t>(kMaxDims)) {
      fail(std::string(what) + ": " + std::to_string(n) + " dimensions (at most " +
           std::to_string(kMaxDims) + ")");
      return o;
    }
    o.n = static_cast<int>(n);
    for (uint32_t i = 0; i < n; ++i) {
      uint64_t v = 0;
      take(v, 2, what);
      o.v[i] = static_cast<int16_t>(static_cast<uint16_t>(v));
    }
    return o;
  }
  /// Reads n doubles into w.
  void row(double* w, int n, const char* what) {
    for (int a = 0; a < n; ++a) w[a] = f64(what);
  }
};

}  // namespace rl
