// SPDX-License-Identifier: Apache-2.0
// msum_experiments_gen: writes one seeded polygon of the paper's families as a .dat file, for scripts/experiments.
//
// Usage: msum_experiments_gen FAMILY SIZE SEED [SCALE]
//   FAMILY: star, comb, fork, knife, random (tests/support/generators.hpp; SIZE is the generator's
//   count argument) or paper-knife (the knife of the paper's Section 5.1: a tall triangle whose base
//   carries SIZE teeth, 2 SIZE + 2 vertices; SCALE is the base width). SCALE defaults to the
//   generators' kDefaultScale. Writes CGAL's .dat format to stdout and "seed_used N" to stderr.
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "support/generators.hpp"

namespace {

using msum::Coord;
using msum::Point;
using msum::Ring;

/// The paper's knife (Fig. 12): base from (0, 0) to (w, 0) with `teeth` teeth of random depth
/// hanging below it, valleys on the base line, apex at (w / 2, 10 w). The valleys are the reflex
/// vertices: joining each to the apex gives the long decomposition, cutting each tooth off along
/// the base line the short one. Counter-clockwise.
Ring paper_knife(int teeth, std::uint64_t seed, Coord w) {
  std::mt19937_64 rng(seed);
  const Coord step = w / teeth;
  Ring ring{{0, 0}};
  for (int i = 0; i < teeth; ++i) {
    // Rejection-free: depth in [step, 2 step) from the top bits (same on every platform).
    const Coord depth = step + static_cast<Coord>(rng() >> 40) % step;
    ring.push_back({i * step + step / 2, -depth});
    ring.push_back({(i + 1) * step, 0});
  }
  ring.push_back({teeth * step / 2, 10 * teeth * step});
  // The ring above runs base left to right below the base line, then up to the apex: that is
  // counter-clockwise.
  return ring;
}

void write_dat(const std::vector<Ring>& rings) {
  auto ring_out = [](const Ring& r) {
    std::cout << r.size() << "\n";
    for (const Point& p : r) std::cout << p.x << " " << p.y << "\n";
  };
  ring_out(rings.front());
  if (rings.size() > 1) {
    std::cout << rings.size() - 1 << "\n";
    for (std::size_t i = 1; i < rings.size(); ++i) ring_out(rings[i]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::cerr << "usage: msum_experiments_gen star|comb|fork|knife|random|paper-knife SIZE SEED [SCALE]\n";
    return 2;
  }
  const std::string family = argv[1];
  const int size = std::atoi(argv[2]);
  const std::uint64_t seed = std::strtoull(argv[3], nullptr, 10);
  const Coord scale = argc == 5 ? std::strtoll(argv[4], nullptr, 10) : msum::gen::kDefaultScale;
  if (size < 1 || scale < 10) {
    std::cerr << "msum_experiments_gen: SIZE must be >= 1 and SCALE >= 10\n";
    return 2;
  }
  std::uint64_t used = seed;
  std::vector<Ring> rings;
  if (family == "paper-knife") {
    rings = {paper_knife(size, seed, scale)};
  } else {
    const std::vector<std::pair<std::string, msum::gen::Family>> names = {
        {"star", msum::gen::Family::Star}, {"comb", msum::gen::Family::Comb}, {"fork", msum::gen::Family::Fork},
        {"knife", msum::gen::Family::Knife}, {"random", msum::gen::Family::RandomSimple}};
    bool found = false;
    for (const auto& [name, f] : names) {
      if (name == family) {
        rings = msum::gen::generate(f, size, seed, scale, &used);
        found = true;
      }
    }
    if (!found) {
      std::cerr << "msum_experiments_gen: unknown family '" << family << "'\n";
      return 2;
    }
  }
  write_dat(rings);
  std::cerr << "seed_used " << used << "\n";
  return 0;
}
