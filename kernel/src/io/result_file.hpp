// The integrity contract of a result file (docs/data-format.md section 1): an HDF5 file
// with a 512-byte userblock that holds the SHA-256 of every byte after it:
//
//   "shearcell-result 1\n"
//   "sha256 <64 lowercase hex digits>\n"
//   "bytes <decimal length of the file after the userblock>\n"
//   zero bytes up to offset 512
//
// The header must be exactly this text followed by zeros, so a change to any byte of the
// file, a truncation or an extension is found by check_result().
#pragma once
#include <cstdint>
#include <string>

#include "io/sha256.hpp"

namespace shearcell {

inline constexpr std::size_t kUserblockSize = 512;

// The 512 bytes of the userblock for a body of `bytes` bytes with digest d.
std::string result_userblock(const Sha256::Digest& d, std::uint64_t bytes);

// Writes the userblock and then `image` (an HDF5 file image made with a 512-byte userblock:
// HDF5 returns it without the userblock) to path: as path + ".partial", fsynced, closed, read back and
// checked, then renamed to path. Throws IoError naming the file and the OS reason; on any
// failure the .partial is removed and nothing appears under path.
void write_sealed_result(const std::string& path, const std::string& image);

// "" when path is a complete, undamaged result file; else the reason (the caller prefixes
// the file name).
std::string check_result(const std::string& path);

}  // namespace shearcell
