#include "sitesim/engine/random.h"

#include <array>

namespace sitesim::engine {

std::uint64_t fnv1a64(std::string_view text) noexcept {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  std::uint64_t z = x + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t stream_key(std::uint64_t seed, std::uint64_t replication,
                         std::string_view name) noexcept {
  return splitmix64(splitmix64(splitmix64(seed) ^ replication) ^ fnv1a64(name));
}

namespace {
// Eight 32-bit words of SplitMix64 output: std::seed_seq then spreads them
// over the whole Mersenne Twister state (both algorithms are fixed by the
// standard, [rand.util.seedseq] and [rand.eng.mers]).
std::seed_seq seed_words(std::uint64_t key) {
  std::array<std::uint32_t, 8> words{};
  std::uint64_t state = key;
  for (std::size_t i = 0; i < words.size(); i += 2) {
    const std::uint64_t r = splitmix64(state);
    state += 0x9e3779b97f4a7c15ULL;
    words[i] = static_cast<std::uint32_t>(r);
    words[i + 1] = static_cast<std::uint32_t>(r >> 32);
  }
  return std::seed_seq(words.begin(), words.end());
}
}  // namespace

RandomStream::RandomStream(std::uint64_t key) {
  std::seed_seq seq = seed_words(key);
  engine_.seed(seq);
}

RandomStream make_stream(std::uint64_t seed, std::uint64_t replication, std::string_view name) {
  return RandomStream(stream_key(seed, replication, name));
}

}  // namespace sitesim::engine
