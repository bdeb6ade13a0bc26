// SHA-256 (FIPS 180-4), written from the standard; the checksum of result files and
// checkpoints (docs/data-format.md). Tested against the standard's published vectors.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace shearcell {

class Sha256 {
 public:
  using Digest = std::array<std::uint8_t, 32>;
  Sha256() { reset(); }
  void reset();
  void update(const void* data, std::size_t n);
  Digest finish();  // the digest of everything given since reset(); then resets
  // The digest so far, leaving the running state as it is (for an append-only stream).
  Digest peek() const {
    Sha256 copy = *this;
    return copy.finish();
  }

  static Digest of(const void* data, std::size_t n) {
    Sha256 h;
    h.update(data, n);
    return h.finish();
  }
  static std::string hex(const Digest& d);

 private:
  void block(const std::uint8_t* p);
  std::array<std::uint32_t, 8> h_{};
  std::array<std::uint8_t, 64> buf_{};
  std::size_t fill_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace shearcell
