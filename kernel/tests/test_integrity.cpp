// SHA-256 against the FIPS 180-4 / NIST example vectors, and the result-file checksum
// contract of docs/data-format.md section 1: a result is accepted only byte for byte as written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "files.hpp"
#include "io/config.hpp"
#include "io/os_file.hpp"
#include "io/result_file.hpp"
#include "io/sha256.hpp"
#include "run/simulation.hpp"
#include "run_options.hpp"

using namespace shearcell;
using namespace shearcell::testing;
namespace fs = std::filesystem;

namespace {

std::string sha(const std::string& s) { return Sha256::hex(Sha256::of(s.data(), s.size())); }

// A two-disk run, small enough to flip many of its bytes.
std::string small_result(const fs::path& dir) {
  nlohmann::json c = {{"scene", "particles"},
                      {"contact", {{"e_n", 0.5}, {"tangential_law", "none"}}},
                      {"particles", {{{"position", {-0.004, 0.0}}, {"velocity", {0.01, 0.0}}, {"radius", 0.0037}},
                                     {{"position", {0.004, 0.0}}, {"velocity", {-0.01, 0.0}}, {"radius", 0.0037}}}},
                      {"protocol", {{"shear_time", 0.01}}},
                      {"output", {{"snapshots", {{"start", 0}, {"interval", 0.001}, {"count", 10}}},
                                  {"observables_interval", 0.001}, {"progress_interval", 1e6}}}};
  const std::string out = (dir / "two.h5").string();
  Simulation sim(parse_config(c));
  EXPECT_EQ(sim.run(straight_run(out)), kOk);
  return out;
}

}  // namespace

TEST(Sha256, Fips180Vectors) {
  // FIPS 180-4 examples (NIST CSRC "SHA256.pdf", "SHA2_Additional.pdf").
  EXPECT_EQ(sha(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrs"
                "mnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(sha(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, EveryLengthAcrossTheBlockBoundariesMatchesPythonHashlib) {
  // Messages of 0..199 bytes (byte i = 7 i + 3 mod 256): the padding cases 55, 56, 63, 64,
  // 119, 120 ... all pass through. Expected: hashlib.sha256 of the concatenated hex digests.
  std::string cat;
  for (int n = 0; n < 200; ++n) {
    std::string m(n, '\0');
    for (int i = 0; i < n; ++i) m[i] = static_cast<char>((i * 7 + 3) % 256);
    cat += sha(m);
  }
  EXPECT_EQ(sha(cat), "466ee381bbc4a6de34133ad71e2d19bd7ac1efe7fbd78829b39564fb7a8e7d20");
}

TEST(Sha256, IncrementalEqualsOneShotAndPeekDoesNotDisturb) {
  std::string m(5000, '\0');
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = static_cast<char>(i * 31 + 7);
  for (std::size_t chunk : {1u, 3u, 63u, 64u, 65u, 1000u}) {
    Sha256 h;
    for (std::size_t at = 0; at < m.size(); at += chunk) {
      h.update(m.data() + at, std::min(chunk, m.size() - at));
      if (at % 7 == 0) {
        const std::size_t end = std::min(at + chunk, m.size());
        EXPECT_EQ(Sha256::hex(h.peek()), sha(m.substr(0, end)));
      }
    }
    EXPECT_EQ(Sha256::hex(h.finish()), sha(m)) << "chunk " << chunk;
  }
}

TEST(ResultFile, HeaderIsTheDocumentedText) {
  const std::string body = "hello";
  const std::string ub = result_userblock(Sha256::of(body.data(), body.size()), body.size());
  ASSERT_EQ(ub.size(), 512u);
  const std::string text = "shearcell-result 1\nsha256 " + sha(body) + "\nbytes 5\n";
  EXPECT_EQ(ub.substr(0, text.size()), text);
  EXPECT_EQ(ub.find_first_not_of('\0', text.size()), std::string::npos);
}

TEST(ResultFile, AWrittenResultVerifiesAndOpensWithItsChecksumHeader) {
  const fs::path dir = fs::temp_directory_path() / "shearcell_integrity_ok";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = small_result(dir);
  EXPECT_EQ(check_result(out), "");
  EXPECT_FALSE(fs::exists(out + ".partial"));
  const std::string bytes = slurp(out);
  EXPECT_EQ(bytes.compare(0, 19, "shearcell-result 1\n"), 0);
  EXPECT_EQ(bytes.compare(512, 8, "\x89HDF\r\n\x1a\n"), 0) << "the HDF5 superblock follows the 512-byte userblock";
  EXPECT_EQ(bytes.substr(26, 64), sha(bytes.substr(512)));
  // The command line: exit 0 and 4.
  const std::string bin = SHEARCELL_BIN;
  EXPECT_EQ(std::system((bin + " verify " + out + " > /dev/null").c_str()), 0);
  spit(dir / "bad.h5", bytes.substr(0, bytes.size() - 1));
  const int rc = std::system((bin + " verify " + (dir / "bad.h5").string() + " 2> " + (dir / "msg").string()).c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == kDamaged) << rc;
  EXPECT_NE(slurp(dir / "msg").find((dir / "bad.h5").string() + ": truncated"), std::string::npos) << slurp(dir / "msg");
  fs::remove_all(dir);
}

TEST(ResultFile, EveryFlippedByteTruncationAndExtensionIsRefused) {
  const fs::path dir = fs::temp_directory_path() / "shearcell_integrity_flip";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = small_result(dir);
  const std::string good = slurp(out);
  const fs::path bad = dir / "bad.h5";
  int tried = 0;
  {
    // Every byte of the header, then every 7th byte of the HDF5 body, each flipped in place
    // and flipped back.
    std::fstream f(out, std::ios::in | std::ios::out | std::ios::binary);
    for (std::size_t at = 0; at < good.size(); at += at < 512 ? 1 : 7) {
      const char flipped = static_cast<char>(good[at] ^ (1 << (at % 8)));
      f.seekp(static_cast<std::streamoff>(at));
      f.put(flipped);
      f.flush();
      EXPECT_FALSE(check_result(out).empty()) << "flip at byte " << at << " not detected";
      f.seekp(static_cast<std::streamoff>(at));
      f.put(good[at]);
      f.flush();
      ++tried;
    }
  }
  ASSERT_EQ(check_result(out), "") << "the file is whole again";
  for (std::size_t len : {std::size_t(0), std::size_t(100), std::size_t(511), std::size_t(512), std::size_t(513),
                          good.size() / 2, good.size() - 1}) {
    spit(bad, good.substr(0, len));
    EXPECT_NE(check_result(bad.string()), "") << "truncated to " << len;
    ++tried;
  }
  spit(bad, good + std::string(1, '\0'));
  EXPECT_NE(check_result(bad.string()).find("extended"), std::string::npos);
  EXPECT_NE(check_result((dir / "missing.h5").string()).find("No such file"), std::string::npos);
  EXPECT_NE(check_result(dir.string()).find("directory"), std::string::npos);
  EXPECT_GT(tried, 1000);
  std::cout << tried + 3 << " damaged results refused (" << good.size() << "-byte file)\n";
  fs::remove_all(dir);
}

TEST(OsFile, ErrorsNameTheFileAndTheReason) {
  try {
    OutFile f("/nonexistent-dir/x.h5", OutFile::kTruncate);
    FAIL() << "created a file in a missing directory";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.h5: No such file or directory"), std::string::npos)
        << e.what();
  }
  std::string s, why;
  EXPECT_FALSE(read_file("/", s, why, 1000));
  EXPECT_EQ(why, "is a directory");
}
