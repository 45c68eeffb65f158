// The 64-bit FNV-1a hash of a byte range: the test tools' fingerprint of a message
// payload, so that two runs (or a run and its replay) compare by a short number per
// message instead of by the bytes. Not for anything that needs collision resistance.
#pragma once

#include <cstddef>
#include <cstdint>

namespace marblebot::test {

inline std::uint64_t fnv1a(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = 1469598103934665603ull;                                  // the FNV offset basis
  for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;  // the FNV prime
  return h;
}

}  // namespace marblebot::test
