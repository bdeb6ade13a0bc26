// What the fuzz targets run on one input, shared with the regression test that replays every
// input the fuzzers ever found (kernel/tests/fuzz_regressions/, test_fuzz_regressions.cpp).
// An input may be refused (ConfigError, DamagedFile, UnstableError); any other exception, a
// crash or a sanitizer report is a finding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace shearcell::fuzz {

// The config reader: the bytes as a config file (parse_json_text, parse_config); a config
// that validates must validate again from its resolved form, to the same resolved form.
void config_one(const std::uint8_t* data, std::size_t size);

// The checkpoint reader: input = uint32 length L (little-endian), L bytes of state file, the
// rest the data file. Parsed without the digests (a fuzzer cannot forge a SHA-256; every
// structural check still runs), applied to a small cell, which then takes a few steps.
void checkpoint_one(const std::uint8_t* data, std::size_t size);

// A real checkpoint of that cell, in the input format (the seed of the corpus).
std::string checkpoint_seed();

}  // namespace shearcell::fuzz
