//===- Crc32c.h - CRC-32C bit by bit, for checking the files' checksums ------===//
//
// The tests' own CRC-32C, written from the definition (RFC 3720 B.4: the
// Castagnoli polynomial, reflected 0x82F63B78, initial value and final xor
// 0xFFFFFFFF), one bit at a time, so it shares no code and no table with
// rigc::format::crc32c. Its test vectors are checked in BytecodeTest.cpp.
// With it a test can seal a file it built or changed by hand: the size and
// checksum fields set as docs/bytecode.md and docs/rig-format.md define them.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rigc::testing {

inline uint32_t bitwiseCrc32c(const uint8_t *data, size_t size) {
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit)
      crc = (crc >> 1) ^ ((crc & 1) ? 0x82F63B78u : 0u);
  }
  return crc ^ 0xFFFFFFFFu;
}

/// The same CRC a byte at a time, from a table of bitwiseCrc32c's steps (so
/// still nothing of the runtime's), for the tests that seal thousands of
/// files; BytecodeTest checks it against bitwiseCrc32c.
inline uint32_t fastCrc32c(const uint8_t *data, size_t size, uint32_t crc = 0) {
  static const std::vector<uint32_t> table = [] {
    std::vector<uint32_t> t(256);
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int bit = 0; bit < 8; ++bit)
        c = (c >> 1) ^ ((c & 1) ? 0x82F63B78u : 0u);
      t[n] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (size_t i = 0; i < size; ++i)
    crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

/// The checksum of a file whose u32 checksum field is at `at`: the CRC of
/// every other byte, in order.
inline uint32_t fileCrc32c(const std::vector<uint8_t> &file, size_t at) {
  return fastCrc32c(file.data() + at + 4, file.size() - at - 4, fastCrc32c(file.data(), at));
}

/// Sets a file's u32 size field (at `sizeAt`) to its length and its checksum
/// field (at `crcAt`) to fileCrc32c, little-endian: what the writers do last.
inline void sealFile(std::vector<uint8_t> &file, size_t sizeAt = 8, size_t crcAt = 12) {
  auto put = [&](size_t at, uint32_t v) {
    for (int k = 0; k < 4; ++k)
      file[at + k] = uint8_t(v >> (8 * k));
  };
  put(sizeAt, uint32_t(file.size()));
  put(crcAt, fileCrc32c(file, crcAt));
}

} // namespace rigc::testing
