// What every libFuzzer target of test/fuzz/ shares: a scratch folder of the process's own
// for the inputs that must be files, and the rule the targets check beyond the sanitizers:
// bad input may only ever be refused with InputError (a one-line error naming the file and
// the field, exit code 2). Any other exception escaping a loader is a finding: it aborts,
// so libFuzzer keeps the input as a crash.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.h"

namespace marblebot::fuzz {

// A folder of this process's own (removed at exit), e.g. /tmp/marblebot-fuzz-1234.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::filesystem::path d =
        std::filesystem::path(
            base ? base : (std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp")) /
        ("marblebot-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratchDir(), ignored);
    });
    return d;
  }();
  return dir;
}

inline std::string writeScratch(const std::string& name, const std::uint8_t* data,
                                std::size_t size) {
  const std::filesystem::path path = scratchDir() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

// Runs `load`; InputError is the accepted refusal, anything else aborts with its message.
template <class F>
void onlyInputErrors(const char* what, F&& load) {
  try {
    load();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz %s: not an InputError: %s\n", what, e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz %s: a non-std exception escaped\n", what);
    std::abort();
  }
}

}  // namespace marblebot::fuzz

#include <vector>

namespace marblebot::fuzz {

// A node's input as a sequence of messages, each framed as one byte of channel (modulo
// `channels`), two of length (little-endian, at most 4096) and that many bytes (fewer at
// the end of the input): the bytes that arrived on the channel, as LCM hands them to the
// node's subscription. message_seeds.cc writes the seeds of corpus/*_messages/ in it.
template <class F>
void forEachMessage(const std::uint8_t* data, std::size_t size, int channels, F&& handle) {
  std::size_t at = 0;
  while (at + 3 <= size) {
    const int channel = data[at] % channels;
    const std::size_t length = (data[at + 1] | (data[at + 2] << 8)) % 4097;
    at += 3;
    const std::size_t n = std::min(length, size - at);
    const std::vector<std::uint8_t> bytes(data + at, data + at + n);
    at += n;
    handle(channel, bytes);
  }
}

}  // namespace marblebot::fuzz
