// sample_mesh_ply MESH.off N OUT.ply [SEED]: N points uniformly on the area of
// a triangle mesh (the speed benchmark's sampler, speed/clouds.h), written as
// a binary PLY (float x y z) while they are drawn, so that clouds of any size
// are written in constant memory.  The clouds of the benchmark of tiled runs
// (scripts/run_tiles.sh).
#include "speed/clouds.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <vector>

int main(int argc, char* argv[])
{
  if (argc < 4) {
    std::cerr << "usage: sample_mesh_ply MESH.off N OUT.ply [SEED]\n";
    return 1;
  }
  try {
    const feature_curves_speed::Mesh_area_sampler sample(argv[1]);
    const unsigned long long n = std::strtoull(argv[2], nullptr, 10);
    std::mt19937 rng(argc > 4 ? unsigned(std::atoi(argv[4])) : 4u);
    std::ofstream out(argv[3], std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << n
        << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    std::vector<float> buffer;
    for (unsigned long long i = 0; i < n; ++i) {
      const auto p = sample(rng);
      buffer.insert(buffer.end(), {float(p.x()), float(p.y()), float(p.z())});
      if (buffer.size() >= (3u << 16) || i + 1 == n) {
        out.write(reinterpret_cast<const char*>(buffer.data()), std::streamsize(buffer.size() * sizeof(float)));
        buffer.clear();
      }
    }
    if (!out) throw std::runtime_error(std::string("cannot write ") + argv[3]);
  } catch (const std::exception& e) {
    std::cerr << "sample_mesh_ply: " << e.what() << "\n";
    std::remove(argv[3]);
    return 1;
  }
  return 0;
}
