// fisheye-phantom: writes the deterministic CT-like phantom as MetaImage (.mhd + .raw).
//   fisheye-phantom OUT.mhd [--size NX NY NZ] [--spacing S] [--seed N]
#include "FisheyePhantom.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char* argv[])
{
  FisheyePhantom::Parameters p;
  std::string out;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--size") && i + 3 < argc)
    {
      for (int a = 0; a < 3; ++a)
      {
        p.Size[a] = std::atoi(argv[++i]);
      }
    }
    else if (!std::strcmp(argv[i], "--spacing") && i + 1 < argc)
    {
      p.Spacing = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
    {
      p.Seed = std::strtoull(argv[++i], nullptr, 10);
    }
    else if (argv[i][0] != '-' && out.empty())
    {
      out = argv[i];
    }
    else
    {
      out.clear();
      break;
    }
  }
  if (out.empty() || p.Size[0] < 1 || p.Size[1] < 1 || p.Size[2] < 1 || !(p.Spacing > 0))
  {
    std::fprintf(stderr,
      "usage: %s OUT.mhd [--size NX NY NZ] [--spacing S] [--seed N]\n"
      "  default: --size 800 75 800 --spacing 10.5 --seed 2017\n",
      argv[0]);
    return 2;
  }
  const FisheyePhantom::Volume volume = FisheyePhantom::Generate(p);
  std::string error;
  if (!FisheyePhantom::WriteMetaImage(volume, out, error))
  {
    std::fprintf(stderr, "fisheye-phantom: %s\n", error.c_str());
    return 1;
  }
  std::printf("fisheye-phantom: wrote %s (%d x %d x %d, spacing %g, %zu pores)\n", out.c_str(),
    p.Size[0], p.Size[1], p.Size[2], p.Spacing, volume.Pores.size());
  return 0;
}
