// The config file reader refuses every malformed input with the file and the JSON position
// or the key (exit 2), and reads every valid one exactly as nlohmann::json does.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "io/json_reader.hpp"
#include "run/simulation.hpp"

using namespace shearcell;
namespace fs = std::filesystem;

namespace {

// The ConfigError message of parsing text, or "" when it parses.
std::string refusal(const std::string& text) {
  try {
    parse_json_text(text, "c.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(JsonReader, TrailingContentIsRefusedWithItsPosition) {
  EXPECT_EQ(refusal("{\"seed\": 1}"), "");
  EXPECT_EQ(refusal("  {\"seed\": 1}\n\n"), "") << "trailing whitespace is fine";
  const std::string m = refusal("{\"seed\": 1}\n{\"seed\": 2}");
  EXPECT_TRUE(has(m, "c.json: not valid JSON at line 2, column 1")) << m;
  EXPECT_TRUE(has(refusal("{\"seed\": 1}}"), "line 1, column 12")) << refusal("{\"seed\": 1}}");
  EXPECT_TRUE(has(refusal("{\"seed\": 1} x"), "expected end of input"));
}

TEST(JsonReader, DeepNestingIsRefusedNotACrash) {
  // The reported case: ~120k levels segfaulted `validate`.
  for (int depth : {65, 1000, 120000}) {
    const std::string text = std::string(depth, '[') + std::string(depth, ']');
    EXPECT_TRUE(has(refusal(text), "nested deeper than 64 levels")) << depth;
  }
  const std::string objects = [] {
    std::string s;
    for (int k = 0; k < 200000; ++k) s += "{\"a\":";
    return s + "1" + std::string(200000, '}');
  }();
  EXPECT_TRUE(has(refusal(objects), "line 1, column 321: nested deeper than 64 levels")) << refusal(objects).substr(0, 200);
  // 64 levels are allowed; brackets inside strings do not count.
  EXPECT_EQ(refusal(std::string(64, '[') + std::string(64, ']')), "");
  EXPECT_EQ(refusal("{\"a\": \"" + std::string(1000, '[') + "\\\"\"}"), "");
}

TEST(JsonReader, NumbersBeyondADoubleNameTheirKey) {
  EXPECT_TRUE(has(refusal("{\"fill\": {\"phi\": 1e999}}"), "fill.phi: number out of range of a double"))
      << refusal("{\"fill\": {\"phi\": 1e999}}");
  EXPECT_TRUE(has(refusal("{\"particles\": [{}, {\"mass\": -1e400}]}"), "particles[1].mass: number out of range"))
      << refusal("{\"particles\": [{}, {\"mass\": -1e400}]}");
  EXPECT_TRUE(has(refusal("{\"a\": [[1, 2e308]]}"), "a[0][1]: number out of range")) << refusal("{\"a\": [[1, 2e308]]}");
  EXPECT_TRUE(has(refusal("{\"a\": NaN}"), "line 1, column"));
}

TEST(JsonReader, DuplicateKeysAreRefused) {
  EXPECT_TRUE(has(refusal("{\"seed\": 1, \"seed\": 2}"), "c.json: not valid JSON: seed: duplicate key"));
  EXPECT_TRUE(has(refusal("{\"fill\": {\"phi\": 0.5, \"phi\": 0.6}}"), "fill.phi: duplicate key"));
  EXPECT_TRUE(has(refusal("{\"species\": [{}, {\"count\": 1, \"count\": 1}]}"), "species[1].count: duplicate key"))
      << refusal("{\"species\": [{}, {\"count\": 1, \"count\": 1}]}");
  EXPECT_EQ(refusal("{\"a\": {\"x\": 1}, \"b\": {\"x\": 1}}"), "") << "equal keys in different objects are fine";
}

TEST(JsonReader, EmptyTruncatedAndNonJsonTextIsRefused) {
  for (const char* t : {"", "   ", "{", "{\"seed\":", "{\"seed\": 1,}", "seed: 1", "{'seed': 1}", "\xff\xfe"})
    EXPECT_TRUE(has(refusal(t), "c.json: not valid JSON")) << t;
}

TEST(JsonReader, ValidFilesReadAsNlohmannReadsThem) {
  for (const char* f : {"examples/couette.json", "examples/two_disks.json"}) {
    const fs::path p = fs::path(SHEARCELL_SOURCE_DIR) / f;
    std::ifstream in(p);
    const nlohmann::json expect = nlohmann::json::parse(in);
    EXPECT_EQ(read_json_file(p.string()), expect) << f;
  }
  const nlohmann::json j = parse_json_text("{\"a\": [1, -2, 3.5, 18446744073709551615, true, null, \"x\"], \"b\": {}}", "t");
  EXPECT_EQ(j, nlohmann::json::parse("{\"a\": [1, -2, 3.5, 18446744073709551615, true, null, \"x\"], \"b\": {}}"));
  EXPECT_TRUE(j["a"][3].is_number_unsigned());
}

TEST(JsonReader, FilesThatCannotBeReadNameTheReason) {
  auto why = [](const std::string& path) {
    try {
      read_json_file(path);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(why(fs::temp_directory_path().string()), fs::temp_directory_path().string() + ": cannot read: is a directory");
  EXPECT_EQ(why("/nonexistent/c.json"), "/nonexistent/c.json: cannot read: No such file or directory");
  // The command line: exit 2 with the message, no crash (was basic_filebuf::underflow).
  const std::string bin = SHEARCELL_BIN;
  const fs::path msg = fs::temp_directory_path() / "shearcell_json_msg";
  for (const std::string cmd : {" validate ", " run "}) {
    const int rc = std::system((bin + cmd + fs::temp_directory_path().string() + (cmd == " run " ? " -o x.h5" : "") + " 2> " +
                                msg.string()).c_str());
    EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == kBadInput) << cmd << rc;
    std::ifstream in(msg);
    const std::string m((std::istreambuf_iterator<char>(in)), {});
    EXPECT_TRUE(has(m, "is a directory")) << m;
  }
  fs::remove(msg);
}

TEST(JsonReader, IntegersAreCheckedBeforeNarrowing) {
  const nlohmann::json j = parse_json_text(
      "{\"a\": 4294967297, \"b\": 2147483648, \"c\": 18446744073709551615, \"d\": -5, \"e\": 3.0, \"f\": 7}", "t");
  auto why = [&](const char* k, std::int64_t lo, std::int64_t hi) {
    JsonReader r(j, "");
    try {
      r.integer(k, 0, lo, hi);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::int64_t imax = 2147483647;
  EXPECT_EQ(why("a", 0, imax), "a: must be in [0, 2147483647], got 4294967297");
  EXPECT_EQ(why("b", 0, imax), "b: must be in [0, 2147483647], got 2147483648");
  EXPECT_TRUE(has(why("c", 0, std::numeric_limits<std::int64_t>::max()), "got 18446744073709551615"));
  EXPECT_TRUE(has(why("c", std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max()), "got 18446744073709551615"))
      << "an unsigned value beyond int64 is refused, not wrapped to -1";
  EXPECT_EQ(why("d", 0, 10), "d: must be in [0, 10], got -5");
  EXPECT_EQ(why("e", 0, 10), "e: must be an integer, got 3.0");
  EXPECT_EQ(why("f", 0, 10), "");
  JsonReader r(j, "");
  EXPECT_EQ(r.integer("a", 0), 4294967297);
  EXPECT_EQ(r.integer("missing", 42, 0, 10), 42) << "the default is not range-checked";
}
